<world>
  <group>
    <models>
      <model file="ok/tri.3d">
        <color>
          <diffuse R="red" G="0" B="0"/>
        </color>
      </model>
    </models>
  </group>
</world>
