<world>
  <group>
    <models>
      <model file="3d_native_index_out_of_range.3d"/>
    </models>
  </group>
</world>
