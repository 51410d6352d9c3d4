

<?xml version="1.0" encoding="UTF-8"?>
<scene>
  <group>
    <translate x="1" y="0" z="oops"/>
  </group>
</scene>
