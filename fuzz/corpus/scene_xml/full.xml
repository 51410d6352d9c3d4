<!-- Every element and attribute of the 2021 dialect (NOTES §5).
     Model files: generator sphere 1 10 10 sphere.3d, generator box 2 1 box.3d -->
<scene>
  <skybox model="box.3d" culling="inverted" top="sky_top.png" bottom="sky_bottom.png"
          left="sky_left.png" right="sky_right.png" front="sky_front.png" back="sky_back.png"/>
  <lights>
    <light type="POINT" x="0" y="10" z="0"
           ambR="0.1" ambG="0.2" ambB="0.3" diffR="0.9" diffG="0.8" diffB="0.7"
           specR="0.5" specG="0.6" specB="0.4"
           attenuation="LINEAR" attFX="1" attFY="0.5" attFZ="0.25"/>
    <light type="POINT" x="5" y="5" z="5" spotDX="-1" spotDY="-1" spotDZ="-1" spotExp="8" spotCutOff="30"/>
    <light type="POINT" x="-5" y="5" z="5" spotDX="1" spotDY="-1" specDZ="-2" spotCutOff="45"/>
    <light type="DIRECTIONAL" x="1" y="1" z="0"/>
    <light type="POINT" x="0" y="0" z="3" attenuation="QUADRATIC"/>
  </lights>
  <group name="sun">
    <rotate time="20" axisX="0" axisY="1" axisZ="0"/>
    <scale x="2" y="2" z="2"/>
    <color r="1" g="0.8" b="0"/>
    <models>
      <model file="sphere.3d" texture="sun.png" description="the sun"
             emissR="1" emissG="0.9" emissB="0.5"/>
    </models>
    <group name="earth">
      <translate time="12" fwd="true">
        <point x="10" y="0" z="0"/>
        <point x="0" y="0" z="-10"/>
        <point x="-10" y="0" z="0"/>
        <point x="0" y="0" z="10"/>
      </translate>
      <rotate angle="23.5" x="0" y="0" z="1"/>
      <models>
        <model file="sphere.3d" texture="earth.png"
               ambR="0.1" ambG="0.1" ambB="0.2" diffR="0.2" diffG="0.4" diffB="0.9"
               specR="0.3" specG="0.3" specB="0.3" shine="40"/>
        <model file="sphere.3d" specular="ambient" ambR="0.5" ambG="0.4" ambB="0.3"/>
        <model file="box.3d" ambient="specular" specR="0.7" specG="0.6" specB="0.5"/>
      </models>
      <input file="parts/moon.xml"/>
    </group>
    <translate x="1" z="2"/>
  </group>
  <group name="second root">
    <translate x="50"/>
    <models><model file="box.3d"/></models>
  </group>
</scene>
