<world>
  <group>
    <transform>
      <rotate angle="1e40" x="0" y="1" z="0"/>
    </transform>
  </group>
</world>
