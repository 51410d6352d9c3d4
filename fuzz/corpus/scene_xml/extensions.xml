<!-- The <world> dialect with every cena extension: skybox, light colours and
     attenuation, spot exponent, group names. Model: generator sphere 1 10 10 sphere.3d -->
<world>
  <window width="512" height="512"/>
  <camera>
    <position x="0" y="5" z="10"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <skybox file="stars.png"/>
  <lights>
    <light type="point" posx="0" posy="4" posz="0">
      <diffuse R="255" G="128" B="0"/>
      <ambient R="10" G="10" B="10"/>
      <specular R="255" G="255" B="255"/>
      <attenuation constant="1" linear="0.1" quadratic="0.01"/>
    </light>
    <light type="spot" posx="0" posy="5" posz="5" dirx="0" diry="-1" dirz="-1" cutoff="20" exponent="16"/>
  </lights>
  <group name="planet">
    <models>
      <model file="sphere.3d">
        <color><diffuse R="0" G="0" B="255"/><shininess value="64"/></color>
      </model>
    </models>
  </group>
</world>
