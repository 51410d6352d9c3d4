<world>
  <group>
    <transform>
      <translate time="-3">
        <point x="0" y="0" z="0"/>
        <point x="1" y="0" z="0"/>
        <point x="0" y="1" z="0"/>
        <point x="0" y="0" z="1"/>
      </translate>
    </transform>
  </group>
</world>
