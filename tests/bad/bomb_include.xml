<!-- 9 files, each including the next ten times: 10^8 groups and models -->
<world>
  <camera><position x="0" y="0" z="5"/><lookAt x="0" y="0" z="0"/><up x="0" y="1" z="0"/></camera>
  <group>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
    <input file="ok/bomb/bomb_include_2.xml"/>
  </group>
</world>
