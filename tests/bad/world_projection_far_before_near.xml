<world>
  <camera>
    <position x="0" y="0" z="5"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="100" far="1"/>
  </camera>
</world>
