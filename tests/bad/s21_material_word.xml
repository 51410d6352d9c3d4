<scene>
  <group>
    <models>
      <model file="ok/tri.3d" diffR="lots"/>
    </models>
  </group>
</scene>
