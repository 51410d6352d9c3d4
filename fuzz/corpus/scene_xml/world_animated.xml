<world>
  <window width="512" height="512"/>
  <camera><position x="10" y="20" z="8"/><lookAt x="0" y="0" z="0"/><up x="0" y="1" z="0"/><projection fov="60" near="1" far="1000"/></camera>
  <lights><light type="spotlight" posX="0" posY="2" posZ="4" dirX="0" dirY="-2" dirZ="-4" cutoff="10"/><light type="directional" dirx="1" diry="1" dirz="0"/></lights>
  <group name="g">
    <transform><rotate time="3" x="0" y="1" z="0"/></transform>
    <group>
      <transform>
        <translate time = "10" align="True"><point x="0" y="0" z="4"/><point x="4" y="0" z="0"/><point x="0" y="0" z="-4"/><point x="-4" y="10" z="0"/></translate>
        <rotate angle="-90" x="1" y="0" z="0"/>
        <scale x="0.5" y="0.5" z="0.5" />>
      </transform>
      <models><model file="teapot.3d"><texture file="t.jpg"/><color><diffuse R="200" G="200" B="0"/><shininess value="128"/></color></model></models>
    </group>
  </group>
</world>
