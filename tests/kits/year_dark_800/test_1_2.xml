<world>
    <window width="800" height="800" />
    <camera>
        <position x="5" y="-2" z="3" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="box.3d" /> <!-- generator box 2 3 box.3d -->
        </models>
    </group>
</world>
