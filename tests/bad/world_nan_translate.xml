<world>
  <group>
    <transform>
      <translate x="NaN" y="0" z="0"/>
    </transform>
    <models><model file="ok/tri.3d"/></models>
  </group>
</world>
