

<?xml version="1.0" encoding="UTF-8"?>
<world>
  <camera>
    <position x="5" y="5" z="5"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <group>
    <transform>
      <translate x="1" y="0" z="0" q="2"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
