<scene>
  <group>
    <rotate angle=45 axisX=0 axisY=1 axisZ=0/>
    <models>
      <model file=tri.3d specR=0.5 specG='0.5' specB=0.5 shine=10 q=1 />
    </models>
  </group>
</scene>
