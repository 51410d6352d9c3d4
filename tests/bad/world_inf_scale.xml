<world>
  <group>
    <transform>
      <scale x="inf" y="1" z="1"/>
    </transform>
  </group>
</world>
