<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,5000.00,0.00" origBoundary="0.00,0.00,5000.00,0.00" projParameter="!"/>

    <edge id="hw" from="hw_start" to="hw_end" priority="1">
        <lane id="hw_0" index="0" speed="33.33" length="5000.00" width="3.50" shape="0.00,-8.75 5000.00,-8.75"/>
        <lane id="hw_1" index="1" speed="33.33" length="5000.00" width="3.50" shape="0.00,-5.25 5000.00,-5.25"/>
        <lane id="hw_2" index="2" speed="33.33" length="5000.00" width="3.50" shape="0.00,-1.75 5000.00,-1.75"/>
    </edge>

    <junction id="hw_end" type="dead_end" x="5000.00" y="0.00" incLanes="hw_0 hw_1 hw_2" intLanes="" shape="5000.00,-10.50 5000.00,0.00"/>
    <junction id="hw_start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>

</net>
