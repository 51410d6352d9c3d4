<!-- Global ambient, 2021 dialect, no lights at all: only emission plus
     GL_LIGHT_MODEL_AMBIENT x material ambient is left. The ambient is the
     current colour (GL_COLOR_MATERIAL): white on the left (its ambR 0.6 is
     overridden), (1, 0.5, 0.25) on the right. The 2021 look (global ambient
     0.2) shows 0.2 of that, the course look (global ambient 1) all of it.
     generator sphere 1 16 16 sphere.3d -->
<scene>
  <camera>
    <position x="0" y="0" z="7"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <group>
    <translate x="-1.5" y="0" z="0"/>
    <color r="1" g="1" b="1"/>
    <models><model file="sphere.3d" ambR="0.6" ambG="0.6" ambB="0.6"/></models>
  </group>
  <group>
    <translate x="1.5" y="0" z="0"/>
    <color r="1" g="0.5" b="0.25"/>
    <models><model file="sphere.3d"/></models>
  </group>
</scene>
