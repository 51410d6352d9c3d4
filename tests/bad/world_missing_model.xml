<world>
  <group>
    <models>
      <model file="no_such_model.3d"/>
    </models>
  </group>
</world>
