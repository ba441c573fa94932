<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-47.75,-47.75,47.75,47.75" origBoundary="-47.75,-47.75,47.75,47.75" projParameter="!"/>

    <edge id=":ring_n0_0" function="internal">
        <lane id=":ring_n0_0_0" index="0" speed="20.00" length="0.10" width="3.50" shape="47.75,0.00 47.75,0.00"/>
    </edge>
    <edge id=":ring_n1_0" function="internal">
        <lane id=":ring_n1_0_0" index="0" speed="20.00" length="0.10" width="3.50" shape="0.00,47.75 0.00,47.75"/>
    </edge>
    <edge id=":ring_n2_0" function="internal">
        <lane id=":ring_n2_0_0" index="0" speed="20.00" length="0.10" width="3.50" shape="-47.75,0.00 -47.75,0.00"/>
    </edge>
    <edge id=":ring_n3_0" function="internal">
        <lane id=":ring_n3_0_0" index="0" speed="20.00" length="0.10" width="3.50" shape="0.00,-47.75 0.00,-47.75"/>
    </edge>

    <edge id="ring0" from="ring_n0" to="ring_n1" priority="1" spreadType="center" shape="47.75,0.00 47.64,3.12 47.34,6.23 46.83,9.31 46.12,12.36 45.21,15.35 44.11,18.27 42.82,21.12 41.35,23.87 39.70,26.53 37.88,29.07 35.90,31.48 33.76,33.76 31.48,35.90 29.07,37.88 26.53,39.70 23.87,41.35 21.12,42.82 18.27,44.11 15.35,45.21 12.36,46.12 9.31,46.83 6.23,47.34 3.12,47.64 0.00,47.75">
        <lane id="ring0_0" index="0" speed="20.00" length="74.99" width="3.50" shape="47.75,0.00 47.64,3.12 47.34,6.23 46.83,9.31 46.12,12.36 45.21,15.35 44.11,18.27 42.82,21.12 41.35,23.87 39.70,26.53 37.88,29.07 35.90,31.48 33.76,33.76 31.48,35.90 29.07,37.88 26.53,39.70 23.87,41.35 21.12,42.82 18.27,44.11 15.35,45.21 12.36,46.12 9.31,46.83 6.23,47.34 3.12,47.64 0.00,47.75"/>
    </edge>
    <edge id="ring1" from="ring_n1" to="ring_n2" priority="1" spreadType="center" shape="0.00,47.75 -3.12,47.64 -6.23,47.34 -9.31,46.83 -12.36,46.12 -15.35,45.21 -18.27,44.11 -21.12,42.82 -23.87,41.35 -26.53,39.70 -29.07,37.88 -31.48,35.90 -33.76,33.76 -35.90,31.48 -37.88,29.07 -39.70,26.53 -41.35,23.87 -42.82,21.12 -44.11,18.27 -45.21,15.35 -46.12,12.36 -46.83,9.31 -47.34,6.23 -47.64,3.12 -47.75,0.00">
        <lane id="ring1_0" index="0" speed="20.00" length="74.99" width="3.50" shape="0.00,47.75 -3.12,47.64 -6.23,47.34 -9.31,46.83 -12.36,46.12 -15.35,45.21 -18.27,44.11 -21.12,42.82 -23.87,41.35 -26.53,39.70 -29.07,37.88 -31.48,35.90 -33.76,33.76 -35.90,31.48 -37.88,29.07 -39.70,26.53 -41.35,23.87 -42.82,21.12 -44.11,18.27 -45.21,15.35 -46.12,12.36 -46.83,9.31 -47.34,6.23 -47.64,3.12 -47.75,0.00"/>
    </edge>
    <edge id="ring2" from="ring_n2" to="ring_n3" priority="1" spreadType="center" shape="-47.75,0.00 -47.64,-3.12 -47.34,-6.23 -46.83,-9.31 -46.12,-12.36 -45.21,-15.35 -44.11,-18.27 -42.82,-21.12 -41.35,-23.87 -39.70,-26.53 -37.88,-29.07 -35.90,-31.48 -33.76,-33.76 -31.48,-35.90 -29.07,-37.88 -26.53,-39.70 -23.87,-41.35 -21.12,-42.82 -18.27,-44.11 -15.35,-45.21 -12.36,-46.12 -9.31,-46.83 -6.23,-47.34 -3.12,-47.64 0.00,-47.75">
        <lane id="ring2_0" index="0" speed="20.00" length="74.99" width="3.50" shape="-47.75,0.00 -47.64,-3.12 -47.34,-6.23 -46.83,-9.31 -46.12,-12.36 -45.21,-15.35 -44.11,-18.27 -42.82,-21.12 -41.35,-23.87 -39.70,-26.53 -37.88,-29.07 -35.90,-31.48 -33.76,-33.76 -31.48,-35.90 -29.07,-37.88 -26.53,-39.70 -23.87,-41.35 -21.12,-42.82 -18.27,-44.11 -15.35,-45.21 -12.36,-46.12 -9.31,-46.83 -6.23,-47.34 -3.12,-47.64 0.00,-47.75"/>
    </edge>
    <edge id="ring3" from="ring_n3" to="ring_n0" priority="1" spreadType="center" shape="0.00,-47.75 3.12,-47.64 6.23,-47.34 9.31,-46.83 12.36,-46.12 15.35,-45.21 18.27,-44.11 21.12,-42.82 23.87,-41.35 26.53,-39.70 29.07,-37.88 31.48,-35.90 33.76,-33.76 35.90,-31.48 37.88,-29.07 39.70,-26.53 41.35,-23.87 42.82,-21.12 44.11,-18.27 45.21,-15.35 46.12,-12.36 46.83,-9.31 47.34,-6.23 47.64,-3.12 47.75,0.00">
        <lane id="ring3_0" index="0" speed="20.00" length="74.99" width="3.50" shape="0.00,-47.75 3.12,-47.64 6.23,-47.34 9.31,-46.83 12.36,-46.12 15.35,-45.21 18.27,-44.11 21.12,-42.82 23.87,-41.35 26.53,-39.70 29.07,-37.88 31.48,-35.90 33.76,-33.76 35.90,-31.48 37.88,-29.07 39.70,-26.53 41.35,-23.87 42.82,-21.12 44.11,-18.27 45.21,-15.35 46.12,-12.36 46.83,-9.31 47.34,-6.23 47.64,-3.12 47.75,0.00"/>
    </edge>

    <junction id="ring_n0" type="priority" x="47.75" y="0.00" incLanes="ring3_0" intLanes=":ring_n0_0_0" shape="49.50,-0.12 46.00,-0.00 49.50,0.12">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring_n1" type="priority" x="0.00" y="47.75" incLanes="ring0_0" intLanes=":ring_n1_0_0" shape="0.12,49.50 0.00,46.00 -0.12,49.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring_n2" type="priority" x="-47.75" y="0.00" incLanes="ring1_0" intLanes=":ring_n2_0_0" shape="-49.50,0.12 -46.00,0.00 -49.50,-0.12">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring_n3" type="priority" x="0.00" y="-47.75" incLanes="ring2_0" intLanes=":ring_n3_0_0" shape="0.00,-46.00 0.12,-49.50 -0.12,-49.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="ring0" to="ring1" fromLane="0" toLane="0" via=":ring_n1_0_0" dir="s" state="M"/>
    <connection from="ring1" to="ring2" fromLane="0" toLane="0" via=":ring_n2_0_0" dir="s" state="M"/>
    <connection from="ring2" to="ring3" fromLane="0" toLane="0" via=":ring_n3_0_0" dir="s" state="M"/>
    <connection from="ring3" to="ring0" fromLane="0" toLane="0" via=":ring_n0_0_0" dir="s" state="M"/>

    <connection from=":ring_n0_0" to="ring0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n1_0" to="ring1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n2_0" to="ring2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n3_0" to="ring3" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
