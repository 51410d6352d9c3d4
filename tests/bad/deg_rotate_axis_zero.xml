<world>
  <camera>
    <position x="0" y="0" z="5"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <group>
    <transform>
      <rotate angle="45" x="0" y="0" z="0"/>
      <rotate time="2" x="0" y="0" z="0"/>
    </transform>
    <models><model file="ok/tri.3d"/></models>
  </group>
</world>
