<world>
    <window width="800" height="800" />
    <camera>
        <position x="4" y="3" z="2" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <transform>
            <rotate angle="30" x="0" y="1" z="0" />
        </transform>
        <models>
            <model file="cone.3d" />
            <model file="plane.3d" />
        </models>
    </group>
</world>
