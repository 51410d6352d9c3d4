<world>
  <group>&nope;</group>
</world>
