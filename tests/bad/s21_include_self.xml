<scene>
  <group>
    <input file="s21_include_self.xml"/>
  </group>
</scene>
