<world>
  <group>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
    <input file="bomb_include_3.xml"/>
  </group>
</world>
