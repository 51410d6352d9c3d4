<!-- 2021 rule: GL_COLOR_MATERIAL (ambient and diffuse) makes the current
     colour replace a model's ambR/diffR: both spheres are orange, although their attributes say blue. Specular (specR, shine)
     and emission (emissR) are glMaterial calls and still show: the right
     sphere has a white highlight and a faint red glow. This is the 2021
     dialect's rule under every look; the course look's global ambient 1
     shows the orange ambient in full.
     generator sphere 1 16 16 sphere.3d -->
<scene>
  <camera>
    <position x="0" y="0" z="7"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights>
    <light type="DIRECTIONAL" x="-0.5" y="0.6" z="1"/>
  </lights>
  <group>
    <color r="1" g="0.55" b="0.1"/>
    <group>
      <translate x="-1.5" y="0" z="0"/>
      <models>
        <model file="sphere.3d" ambR="0" ambG="0" ambB="0.4" diffR="0" diffG="0.2" diffB="1"/>
      </models>
    </group>
    <group>
      <translate x="1.5" y="0" z="0"/>
      <models>
        <model file="sphere.3d" ambR="0" ambG="0" ambB="0.4" diffR="0" diffG="0.2" diffB="1"
               specR="1" specG="1" specB="1" shine="30" emissR="0.15" emissG="0" emissB="0"/>
      </models>
    </group>
  </group>
</scene>
