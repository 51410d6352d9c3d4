<world>
  <group>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
    <input file="bomb_include_4.xml"/>
  </group>
</world>
