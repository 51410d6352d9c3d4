<scene>
  <group>
    <models>
      <model file="ok/tri.3d"
    </models>
  </group>
</scene>
