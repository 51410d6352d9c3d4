<world>
  <camera>
    <position x="0" y="0" z="5"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <group>
    <transform>
      <translate time="4" align="true">
        <point x="1" y="1" z="1"/>
        <point x="1" y="1" z="1"/>
        <point x="1" y="1" z="1"/>
        <point x="1" y="1" z="1"/>
      </translate>
    </transform>
    <models><model file="ok/tri.3d"/></models>
  </group>
</world>
