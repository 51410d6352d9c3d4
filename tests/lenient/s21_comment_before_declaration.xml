<!-- phase 4 -->
<?xml version="1.0"?>
<scene>
  <group>
    <translate x="1" y="0" z="0" q="2"/>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</scene>
