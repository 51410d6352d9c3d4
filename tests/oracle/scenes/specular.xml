<!-- Specular highlights, course dialect: GL's Blinn term with a non-local
     viewer (h = normalize(l + (0,0,1)) in eye space), shininess 60 on the
     left, 8 on the right; the specular colour is white, the diffuse blue.
     generator sphere 1 24 24 sphere24.3d -->
<world>
  <window width="320" height="240"/>
  <camera>
    <position x="0" y="0" z="6"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="directional" dirx="-0.5" diry="0.6" dirz="1"/>
  </lights>
  <group>
    <transform><translate x="-1.5" y="0" z="0"/></transform>
    <models>
      <model file="sphere24.3d">
        <color>
          <diffuse R="40" G="70" B="200"/>
          <ambient R="10" G="10" B="30"/>
          <specular R="255" G="255" B="255"/>
          <shininess value="60"/>
        </color>
      </model>
    </models>
  </group>
  <group>
    <transform><translate x="1.5" y="0" z="0"/></transform>
    <models>
      <model file="sphere24.3d">
        <color>
          <diffuse R="40" G="70" B="200"/>
          <ambient R="10" G="10" B="30"/>
          <specular R="200" G="200" B="200"/>
          <shininess value="8"/>
        </color>
      </model>
    </models>
  </group>
</world>
