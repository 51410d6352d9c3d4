<world>
  <group>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
    <input file="bomb_include_5.xml"/>
  </group>
</world>
