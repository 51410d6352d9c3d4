<world>
    <window width="512" height="512" />
    <camera>
        <position x="3" y="3" z="4" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="teapot.3d" /> <!-- generator patch bump.patch 4 bezier.3d -->
        </models>
    </group>
</world>
