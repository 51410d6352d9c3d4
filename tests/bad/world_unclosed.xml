<world>
  <group>
    <models>
      <model file="ok/tri.3d"/>
  </group>
</world>
