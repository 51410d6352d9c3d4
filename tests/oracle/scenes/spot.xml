<!-- A spot light, course dialect: cutoff 20 degrees, exponent 10, on a
     floor of 20 x 20 quads lit per vertex (Gouraud), so the cone's edge
     follows the grid. A second, directional light is dim and bluish.
     generator plane 10 20 floor10.3d -->
<world>
  <window width="320" height="240"/>
  <camera>
    <position x="0" y="6" z="8"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="spot" posx="1" posy="4" posz="2" dirx="-1" diry="-4" dirz="-3" cutoff="20" exponent="10"/>
    <light type="directional" dirx="-1" diry="1" dirz="0">
      <diffuse R="30" G="40" B="90"/>
      <specular R="0" G="0" B="0"/>
    </light>
  </lights>
  <group>
    <models>
      <model file="floor10.3d">
        <color><diffuse R="230" G="220" B="200"/><ambient R="20" G="20" B="20"/></color>
      </model>
    </models>
  </group>
</world>
