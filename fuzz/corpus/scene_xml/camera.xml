<!-- The 2021 dialect with our extensions: <window> and <camera> as in <world>. -->
<scene>
  <window width="640" height="480"/>
  <camera>
    <position x="0" y="30" z="60"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="45" near="0.5" far="500"/>
  </camera>
  <group><models><model file="box.3d"/></models></group>
</scene>
