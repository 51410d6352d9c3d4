<scene>
  <group>
    <translate x="1" y="0" z="oops"/>
  </group>
</scene>
