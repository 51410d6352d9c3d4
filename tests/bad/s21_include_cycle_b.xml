<scene>
  <group>
    <scale x="2" y="2" z="2"/>
    <input file="s21_include_cycle_a.xml"/>
  </group>
</scene>
