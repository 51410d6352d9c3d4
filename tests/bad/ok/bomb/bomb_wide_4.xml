<world>
  <group>
    <models><model file="../tri.3d"/></models>
  </group>
</world>
