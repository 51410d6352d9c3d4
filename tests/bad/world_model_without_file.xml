<world>
  <group>
    <models>
      <model/>
    </models>
  </group>
</world>
