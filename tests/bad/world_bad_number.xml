<world>
  <group>
    <transform>
      <translate x="1" y="two" z="0"/>
    </transform>
  </group>
</world>
