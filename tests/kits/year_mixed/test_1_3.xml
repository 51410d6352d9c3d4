<world>
    <window width="600" height="450" />
    <camera>
        <position x="4" y="3" z="5" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="box_1_2.3d" />
        </models>
    </group>
</world>
