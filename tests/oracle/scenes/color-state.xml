<!-- 2021 rule: <color> is glColor, GL state and not scope. It stays in force,
     in document order, for everything drawn after it: later siblings, their
     children, and a parent's later siblings too (the colour is not pushed).
     Expected, left to right: red, red, red (with a blue child above it),
     blue, green; under every look (the dialect decides what <color> means).
     The course look's global ambient 1 makes the colours flat and bright.
     generator sphere 1 16 16 sphere.3d -->
<scene>
  <camera>
    <position x="0" y="1" z="14"/>
    <lookAt x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="0.3" y="0.5" z="1"/>
  </lights>
  <group>
    <translate x="-6" y="0" z="0"/>
    <color r="1" g="0" b="0"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <translate x="-3" y="0" z="0"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <models><model file="sphere.3d"/></models>
    <group>
      <translate x="0" y="3" z="0"/>
      <color r="0.2" g="0.4" b="1"/>
      <models><model file="sphere.3d"/></models>
    </group>
  </group>
  <group>
    <translate x="3" y="0" z="0"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <translate x="6" y="0" z="0"/>
    <color r="0" g="1" b="0.3"/>
    <models><model file="sphere.3d"/></models>
  </group>
</scene>
