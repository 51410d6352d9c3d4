<!-- A spot light, 2021 dialect: type SPOT at x y z, spotDX/DY/DZ, cutoff 20,
     exponent 10, linear attenuation (attFX 1, attFY 0.05), on the floor of
     spot.xml.
     generator plane 10 20 floor10.3d -->
<scene>
  <camera>
    <position x="0" y="6" z="8"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="SPOT" x="1" y="4" z="2" spotDX="-1" spotDY="-4" spotDZ="-3"
           spotCutOff="20" spotExp="10" attFX="1" attFY="0.05" attFZ="0"/>
  </lights>
  <group>
    <color r="0.9" g="0.85" b="0.8"/>
    <models><model file="floor10.3d"/></models>
  </group>
</scene>
