<!-- 2021 rule: the colour state carries over from one frame to the next.
     With no skybox to reset it, the steady-state picture draws the first
     sphere (before any <color>) in the document's last colour: green, red,
     green. (Only the very first frame would show it white.)
     generator sphere 1 16 16 sphere.3d -->
<scene>
  <camera>
    <position x="0" y="0" z="9"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="0.2" y="0.5" z="1"/>
  </lights>
  <group>
    <translate x="-3" y="0" z="0"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <color r="1" g="0.2" b="0.2"/>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <translate x="3" y="0" z="0"/>
    <color r="0.3" g="1" b="0.3"/>
    <models><model file="sphere.3d"/></models>
  </group>
</scene>
