<scene>
  <skybox model="ok/tri.3d" culling="sideways" top="ok/tex.png" bottom="ok/tex.png" left="ok/tex.png" right="ok/tex.png" front="ok/tex.png" back="ok/tex.png"/>
</scene>
