   <?xml version="1.0"?>
<scene>
  <group>
    <rotate angle=45 axisY=1/>
    <models><model file="ok/tri.3d"/></models>
  </group>
</scene>
