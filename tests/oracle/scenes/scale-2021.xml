<!-- Scaled models, 2021 dialect. The 2021 look has no GL_NORMALIZE and no
     GL_RESCALE_NORMAL: a model scaled by s has normals of length 1/s, so it is
     lit 1/s as brightly (left to right: scale 2 is dimmer, 1 is the
     reference, 0.5 is brighter and saturates; the non-uniform one is lit
     unevenly). The course look rescales the normals (exact for uniform
     scales): the three round spheres are lit alike.
     generator sphere 1 16 16 sphere.3d -->
<scene>
  <camera>
    <position x="0" y="0" z="9"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="0.4" y="0.6" z="1"/>
  </lights>
  <group>
    <color r="0.8" g="0.8" b="0.8"/>
    <group>
      <translate x="-4.3" y="0" z="0"/>
      <scale x="2" y="2" z="2"/>
      <models><model file="sphere.3d"/></models>
    </group>
    <group>
      <translate x="-0.8" y="0" z="0"/>
      <models><model file="sphere.3d"/></models>
    </group>
    <group>
      <translate x="1.4" y="0" z="0"/>
      <scale x="0.5" y="0.5" z="0.5"/>
      <models><model file="sphere.3d"/></models>
    </group>
    <group>
      <translate x="4.3" y="0" z="0"/>
      <scale x="1.6" y="0.6" z="1"/>
      <models><model file="sphere.3d"/></models>
    </group>
  </group>
</scene>
