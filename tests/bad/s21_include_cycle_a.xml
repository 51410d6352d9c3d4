<scene>
  <group>
    <input file="s21_include_cycle_b.xml"/>
  </group>
</scene>
