<world>
  <camera>
    <position x="0" y="0" z="5"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="0" near="1" far="100"/>
  </camera>
</world>
