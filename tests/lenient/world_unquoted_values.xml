<world>
  <camera>
    <position x=5 y=5 z=5 />
    <lookAt x=0 y=0 z=0/>
  </camera>
  <group>
    <transform>
      <rotate angle=-90 x="1" y=0 z=0 q=7/>
      <translate x=1.5 y="2" z=-3 />>
      <scale x=2 y=2 z=2//>
    </transform>
    <models>
      <model file=tri.3d/>
    </models>
  </group>
</world>
