<world>
  <camera>
    <position x="0" y="0" z="5"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <group>
    <transform>
      <translate time="0" align="true">
        <point x="0" y="0" z="0"/>
        <point x="1" y="0" z="0"/>
        <point x="1" y="1" z="0"/>
        <point x="0" y="1" z="0"/>
      </translate>
      <rotate time="0" x="0" y="1" z="0"/>
    </transform>
    <models><model file="ok/tri.3d"/></models>
  </group>
</world>
