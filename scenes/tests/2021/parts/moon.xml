<!-- Included by ../full.xml: its groups go where the <input> is. -->
<scene>
  <group name="moon">
    <translate x="2" y="0" z="0"/>
    <scale x="0.3" y="0.3" z="0.3"/>
    <models><model file="../sphere.3d"/></models>
  </group>
  <group name="moon 2">
    <translate x="-2"/>
    <models><model file="../sphere.3d" texture="../moon.png"/></models>
  </group>
</scene>
