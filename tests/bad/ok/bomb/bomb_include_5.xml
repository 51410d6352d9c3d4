<world>
  <group>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
    <input file="bomb_include_6.xml"/>
  </group>
</world>
