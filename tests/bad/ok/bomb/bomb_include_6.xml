<world>
  <group>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
    <input file="bomb_include_7.xml"/>
  </group>
</world>
