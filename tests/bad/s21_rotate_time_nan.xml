<scene>
  <group>
    <rotate time="nan" axisX="0" axisY="1" axisZ="0"/>
  </group>
</scene>
