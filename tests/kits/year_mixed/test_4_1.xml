<world>
    <window width="512" height="512" />
    <camera>
        <position x="2" y="2" z="3" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <lights>
        <light type="directional" dirx="1" diry="0.7" dirz="0.5" />
    </lights>
    <group>
        <models>
            <model file="sphere.3d"> <!-- generator sphere 1 16 16 sphere.3d -->
                <color>
                    <diffuse R="200" G="120" B="40" />
                    <ambient R="50" G="30" B="10" />
                </color>
            </model>
        </models>
    </group>
</world>
