<!-- Scaled models, course dialect: the same four spheres as scale-2021.xml
     (scale 2, 1, 0.5 and 1.6 0.6 1). The course look has GL_RESCALE_NORMAL:
     uniform scales are lit as unscaled; for the non-uniform one the rescale
     factor (from the normal matrix's third row) does not make every normal
     unit length. The 2021 look lights them 1/s as brightly.
     generator sphere 1 16 16 sphere.3d -->
<world>
  <window width="320" height="240"/>
  <camera>
    <position x="0" y="0" z="9"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="directional" dirx="0.4" diry="0.6" dirz="1"/>
  </lights>
  <group>
    <transform><translate x="-4.3" y="0" z="0"/><scale x="2" y="2" z="2"/></transform>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <transform><translate x="-0.8" y="0" z="0"/></transform>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <transform><translate x="1.4" y="0" z="0"/><scale x="0.5" y="0.5" z="0.5"/></transform>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <transform><translate x="4.3" y="0" z="0"/><scale x="1.6" y="0.6" z="1"/></transform>
    <models><model file="sphere.3d"/></models>
  </group>
</world>
