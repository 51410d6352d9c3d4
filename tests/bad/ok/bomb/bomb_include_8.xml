<world>
  <group>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
    <input file="bomb_include_9.xml"/>
  </group>
</world>
