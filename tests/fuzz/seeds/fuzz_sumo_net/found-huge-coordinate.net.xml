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
    <edge id="2_0>2_1" from="2_0" to="2_1" priority="1">
        <lane id="2_0>2_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="2_1>2_0" from="2_1" to="2_0" priority="1">
        <lane id="2_1>2_0_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="2_1>2_2" from="2_1" to="2_2" priority="1">
        <lane id="2_1>2_2_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="2_2>2_1" from="2_2" to="2_1" priority="1">
        <lane id="2_2>2_1_0" index="0" speed="10.00" length="100.00" shape="0,0 100,0"/>
    </edge>
    <edge id="walk" from="0_0" to="2_2"><lane id="walk_0" index="0" allow="pedestrian" speed="2" length="300" shape="0,0 200,200"/></edge>
    <junction id="0_0" type="priority" x="0.00" y="05555555555555555555555555555555555555555555555.00" incLanes="" intLanes="" shape=""/>
    <junction id="0_1" type="prioritÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿy" x="050.00" y="0.00" incLanes="" intLanes="" shape=""/>
    <junction id="0_2" type="priority" x="200.00" y="0.00" incLanes="" intLanes="" shape=""/>
    <junction id="1_0" type="priority" x="0.00" y="100.00" incLanes="" intLanes="" shape=""/>
    <junction id="1_1" type="priority" x="100.00" y="100.00" incLanes="" intLanes="" shape=""/>
    <junction id="1_2" type="priority" x="200.00" y="100.00" incLanes="" intLanes="" shape=""/>
    <junction id="2_0" type="priority" x="0.00" y="200.00" incLanes="" intLanes="" shape=""/>
    <junction id="2_1" type="priority" x="100.00" y="200.00" incLanes="" intLanes="" shape=""/>
    <junction id="2_2" type="priority" x="200.00" y="200.00" incLanes="" intLanes="" shape=""/>
    <junction id=":1_1_0" type="int””””””””””””””””””””””””””””””””””””””””””””””””””””””””””””””””””””””ernal" x="100" y="100"/>
</net>
