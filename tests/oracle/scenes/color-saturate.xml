<!-- 2021 rule: <color r g b/> is glColor3f with the values as given. Above 1
     they are not clamped (nor read as 0-255): the lit colour clamps only after
     lighting. Left: r = 255 saturates red even in the shade (ambient 0.2 x 255),
     g = 0.5 is a normal half green. Middle: 2.0 doubles the light and saturates
     where n.l > 0.3. Right: 0.5 for comparison.
     generator sphere 1 16 16 sphere.3d -->
<scene>
  <camera>
    <position x="0" y="0" z="9"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="1" y="0.4" z="0.5"/>
  </lights>
  <group>
    <translate x="-3" y="0" z="0"/>
    <color r="255" g="0.5" b="0"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <color r="2" g="2" b="2"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <translate x="3" y="0" z="0"/>
    <color r="0.5" g="0.5" b="0.5"/>
    <models><model file="sphere.3d"/></models>
  </group>
</scene>
