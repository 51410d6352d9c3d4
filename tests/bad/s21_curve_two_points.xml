<scene>
  <group>
    <translate time="4" fwd="true">
      <point x="0" y="0" z="0"/>
      <point x="1" y="0" z="0"/>
    </translate>
  </group>
</scene>
