<!-- Texture filtering, course dialect: a fine checker on a floor seen at a
     grazing angle, magnified near the camera and strongly minified far away.
     The course look samples GL_LINEAR from the full image only (the far
     checks alias into moire); the 2021 look samples GL_NEAREST_MIPMAP_LINEAR
     from generated mipmaps (the far floor fades to the checks' average).
     Both modulate the lit colour (GL_MODULATE) and repeat.
     generator plane 40 4 floor.3d -->
<world>
  <window width="320" height="240"/>
  <camera>
    <position x="0" y="1.2" z="21"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="0.5" far="100"/>
  </camera>
  <lights>
    <light type="directional" dirx="0" diry="1" dirz="0"/>
  </lights>
  <group>
    <models>
      <model file="floor.3d"><texture file="checker.png"/></model>
    </models>
  </group>
</world>
