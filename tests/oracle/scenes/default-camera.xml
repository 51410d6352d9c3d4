<!-- The 2021 engine's defaults: no <window> (1366x768) and no <camera> (the
     orbit camera at radius 150, beta 0.5 rad, alpha 0: the eye at
     (0, 150 sin 0.5, 150 cos 0.5) looking at the origin, fov 90, near 1, far
     1000). A floor, a big sphere at the origin and four markers along the
     axes show where the camera is and which way it looks.
     generator plane 200 20 floor.3d
     generator sphere 20 16 16 sphere20.3d
     generator sphere 15 12 12 sphere15.3d
     (Sized by the generator, not by <scale>: the 2021 look does not
     renormalise, so a scaled sphere would be lit 1/s as brightly.) -->
<scene>
  <lights>
    <light type="POINT" x="40" y="120" z="80"/>
  </lights>
  <group>
    <color r="0.5" g="0.5" b="0.55"/>
    <translate x="0" y="-20" z="0"/>
    <models><model file="floor.3d"/></models>
  </group>
  <group>
    <color r="1" g="0.9" b="0.6"/>
    <models><model file="sphere20.3d"/></models>
  </group>
  <group>
    <color r="1" g="0.2" b="0.2"/>
    <translate x="70" y="0" z="0"/>
    <models><model file="sphere15.3d"/></models>
  </group>
  <group>
    <color r="0.3" g="0.4" b="1"/>
    <translate x="0" y="0" z="70"/>
    <models><model file="sphere15.3d"/></models>
  </group>
  <group>
    <color r="0.2" g="1" b="0.3"/>
    <translate x="-70" y="0" z="-40"/>
    <models><model file="sphere15.3d"/></models>
  </group>
  <group>
    <color r="1" g="1" b="1"/>
    <translate x="0" y="60" z="0"/>
    <models><model file="sphere15.3d"/></models>
  </group>
</scene>
