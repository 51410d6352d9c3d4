<!-- Texture filtering, 2021 dialect: the floor of texture-grazing.xml. The
     2021 look: min filter GL_NEAREST_MIPMAP_LINEAR over generated mipmaps,
     mag GL_LINEAR; the course look: GL_LINEAR both ways, no mipmaps.
     generator plane 40 4 floor.3d -->
<scene>
  <camera>
    <position x="0" y="1.2" z="21"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="0.5" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="0" y="1" z="0"/>
  </lights>
  <group>
    <color r="0.8" g="0.8" b="0.8"/>
    <models><model file="floor.3d" texture="checker.png"/></models>
  </group>
</scene>
