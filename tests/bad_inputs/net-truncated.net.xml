<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>
    <edge id=":1_1_0" function="internal"><lane id=":1_1_0_0" index="0" speed="5" length="3" shape="0,0 1,1"/></edge>
    <edge id="0_0>0_1" from="0_0" to="0_1" priority="1">
        <lane id="0_0>0_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="0_1>0_0" from="0_1" to="0_0" priority="1">
        <lane id="0_1>0_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="0_0>1_0" from="0_0" to="1_0" priority="1">
        <lane id="0_0>1_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_0>0_0" from="1_0" to="0_0" priority="1">
        <lane id="1_0>0_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="0_1>0_2" from="0_1" to="0_2" priority="1">
        <lane id="0_1>0_2_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="0_2>0_1" from="0_2" to="0_1" priority="1">
        <lane id="0_2>0_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="0_1>1_1" from="0_1" to="1_1" priority="1">
        <lane id="0_1>1_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_1>0_1" from="1_1" to="0_1" priority="1">
        <lane id="1_1>0_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="0_2>1_2" from="0_2" to="1_2" priority="1">
        <lane id="0_2>1_2_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_2>0_2" from="1_2" to="0_2" priority="1">
        <lane id="1_2>0_2_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_0>1_1" from="1_0" to="1_1" priority="1">
        <lane id="1_0>1_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_1>1_0" from="1_1" to="1_0" priority="1">
        <lane id="1_1>1_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_0>2_0" from="1_0" to="2_0" priority="1">
        <lane id="1_0>2_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="2_0>1_0" from="2_0" to="1_0" priority="1">
        <lane id="2_0>1_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="1_1>1_2" from="1_1" 