<world>
  <camera>
    <position x="0" y="0" z="5"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <lights><light type="point" posx="0" posy="3" posz="3"/></lights>
  <group>
    <transform><scale x="0" y="0" z="0"/></transform>
    <models><model file="ok/tri.3d"/></models>
  </group>
  <group>
    <transform><scale x="1" y="0" z="1"/></transform>
    <models><model file="ok/tri.3d"/></models>
  </group>
</world>
