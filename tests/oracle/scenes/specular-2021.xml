<!-- Specular highlights, 2021 dialect: specR/shine are glMaterial calls
     and show under COLOR_MATERIAL (which only takes ambient and diffuse).
     Left shine 60, right shine 8 with a dimmer specular colour.
     generator sphere 1 24 24 sphere24.3d -->
<scene>
  <camera>
    <position x="0" y="0" z="6"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="-0.5" y="0.6" z="1"/>
  </lights>
  <group>
    <color r="0.15" g="0.3" b="0.8"/>
    <group>
      <translate x="-1.5" y="0" z="0"/>
      <models><model file="sphere24.3d" specR="1" specG="1" specB="1" shine="60"/></models>
    </group>
    <group>
      <translate x="1.5" y="0" z="0"/>
      <models><model file="sphere24.3d" specR="0.8" specG="0.8" specB="0.8" shine="8"/></models>
    </group>
  </group>
</scene>
