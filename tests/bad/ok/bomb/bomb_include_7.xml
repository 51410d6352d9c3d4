<world>
  <group>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
    <input file="bomb_include_8.xml"/>
  </group>
</world>
