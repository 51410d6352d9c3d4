<world>
  <group>
    <transform>
    </group>
  </transform>
</world>
