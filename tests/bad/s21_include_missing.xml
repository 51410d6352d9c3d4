<scene>
  <group>
    <input file="no_such_scene.xml"/>
  </group>
</scene>
