<world>
  <group>
    <transform>
      <rotate angle=-90 x=1 y=0 z=0/><translate x=1 y=two z=0/>
    </transform>
  </group>
</world>
