<!-- Global ambient, course dialect, no lights: the course look (global
     ambient 1) shows each model's ambient colour as it is written (left: the
     default 50, right: 200 100 50); the 2021 look (global ambient 0.2) a
     fifth of it.
     generator sphere 1 16 16 sphere.3d -->
<world>
  <window width="320" height="240"/>
  <camera>
    <position x="0" y="0" z="7"/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <group>
    <transform><translate x="-1.5" y="0" z="0"/></transform>
    <models><model file="sphere.3d"/></models>
  </group>
  <group>
    <transform><translate x="1.5" y="0" z="0"/></transform>
    <models>
      <model file="sphere.3d">
        <color><ambient R="200" G="100" B="50"/></color>
      </model>
    </models>
  </group>
</world>
