<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T03:47:38.650945+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="6"/>
        <grid.length value="150"/>
    </grid_network>

    <output>
        <output-file value="/tmp/cosim_networks/.grid-b150-l2-n6.20239.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.5"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,750.00,750.00" origBoundary="0.00,0.00,750.00,750.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="-5.25,7.00 -4.48,1.64 -2.19,-2.19 1.64,-4.48 7.00,-5.25"/>
        <lane id=":A0_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="-1.75,7.00 -1.20,3.17 0.44,0.44 3.17,-1.20 7.00,-1.75"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="7.00,5.25 6.23,5.36 5.69,5.69 5.36,6.23 5.25,7.00"/>
        <lane id=":A0_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="7.00,1.75 4.70,2.08 3.06,3.06 2.08,4.70 1.75,7.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,161.00 -5.25,139.00"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,161.00 -1.75,139.00"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-1.75,161.00 -0.95,155.42"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-0.95,155.42 1.44,151.44 5.42,149.05 11.00,148.25"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,155.25 8.48,155.61 6.69,156.69 5.61,158.48 5.25,161.00"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="11.00,151.75 5.42,150.95 1.44,148.56 -0.95,144.58 -1.75,139.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,139.00 5.61,141.52 6.69,143.31 8.48,144.39 11.00,144.75"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,139.00 5.25,161.00"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,139.00 1.75,161.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,311.00 -5.25,289.00"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,311.00 -1.75,289.00"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-1.75,311.00 -0.95,305.42"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-0.95,305.42 1.44,301.44 5.42,299.05 11.00,298.25"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,305.25 8.48,305.61 6.69,306.69 5.61,308.48 5.25,311.00"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="11.00,301.75 5.42,300.95 1.44,298.56 -0.95,294.58 -1.75,289.00"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,289.00 5.61,291.52 6.69,293.31 8.48,294.39 11.00,294.75"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,289.00 5.25,311.00"/>
        <lane id=":A2_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,289.00 1.75,311.00"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,461.00 -5.25,439.00"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,461.00 -1.75,439.00"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-1.75,461.00 -0.95,455.42"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-0.95,455.42 1.44,451.44 5.42,449.05 11.00,448.25"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,455.25 8.48,455.61 6.69,456.69 5.61,458.48 5.25,461.00"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="11.00,451.75 5.42,450.95 1.44,448.56 -0.95,444.58 -1.75,439.00"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,439.00 5.61,441.52 6.69,443.31 8.48,444.39 11.00,444.75"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,439.00 5.25,461.00"/>
        <lane id=":A3_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,439.00 1.75,461.00"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,611.00 -5.25,589.00"/>
        <lane id=":A4_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,611.00 -1.75,589.00"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-1.75,611.00 -0.95,605.42"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-0.95,605.42 1.44,601.44 5.42,599.05 11.00,598.25"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,605.25 8.48,605.61 6.69,606.69 5.61,608.48 5.25,611.00"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="11.00,601.75 5.42,600.95 1.44,598.56 -0.95,594.58 -1.75,589.00"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,589.00 5.61,591.52 6.69,593.31 8.48,594.39 11.00,594.75"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,589.00 5.25,611.00"/>
        <lane id=":A4_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,589.00 1.75,611.00"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="7.00,755.25 1.64,754.48 -2.19,752.19 -4.48,748.36 -5.25,743.00"/>
        <lane id=":A5_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="7.00,751.75 3.17,751.20 0.44,749.56 -1.20,746.83 -1.75,743.00"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="5.25,743.00 5.36,743.77 5.69,744.31 6.23,744.64 7.00,744.75"/>
        <lane id=":A5_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="1.75,743.00 2.08,745.30 3.06,746.94 4.70,747.92 7.00,748.25"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="144.75,11.00 144.39,8.48 143.31,6.69 141.52,5.61 139.00,5.25"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.55" length="20.56" width="3.50" shape="148.25,11.00 149.05,5.42 151.44,1.44 155.42,-0.95 161.00,-1.75"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="161.00,5.25 158.48,5.61 156.69,6.69 155.61,8.48 155.25,11.00"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="161.00,5.25 139.00,5.25"/>
        <lane id=":B0_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="161.00,1.75 139.00,1.75"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="139.00,-5.25 161.00,-5.25"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="139.00,-1.75 161.00,-1.75"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="139.00,-1.75 144.58,-0.95"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="144.58,-0.95 148.56,1.44 150.95,5.42 151.75,11.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="144.75,161.00 144.39,158.48 143.31,156.69 141.52,155.61 139.00,155.25"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="144.75,161.00 144.75,139.00"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="148.25,161.00 148.25,139.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="148.25,161.00 149.05,155.42"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="149.05,155.42 151.44,151.44 155.42,149.05 161.00,148.25"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="161.00,155.25 158.48,155.61 156.69,156.69 155.61,158.48 155.25,161.00"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="161.00,155.25 139.00,155.25"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="161.00,151.75 139.00,151.75"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="161.00,151.75 155.42,150.95 151.44,148.56 149.05,144.58 148.25,139.00"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="155.25,139.00 155.61,141.52 156.69,143.31 158.48,144.39 161.00,144.75"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="155.25,139.00 155.25,161.00"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="151.75,139.00 151.75,161.00"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="151.75,139.00 150.95,144.58"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="150.95,144.58 148.56,148.56 144.58,150.95 139.00,151.75"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="139.00,144.75 141.52,144.39 143.31,143.31 144.39,141.52 144.75,139.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="139.00,144.75 161.00,144.75"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="139.00,148.25 161.00,148.25"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="139.00,148.25 144.58,149.05 148.56,151.44 150.95,155.42 151.75,161.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="144.75,311.00 144.39,308.48 143.31,306.69 141.52,305.61 139.00,305.25"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="144.75,311.00 144.75,289.00"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="148.25,311.00 148.25,289.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="148.25,311.00 149.05,305.42"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="149.05,305.42 151.44,301.44 155.42,299.05 161.00,298.25"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="161.00,305.25 158.48,305.61 156.69,306.69 155.61,308.48 155.25,311.00"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="161.00,305.25 139.00,305.25"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="161.00,301.75 139.00,301.75"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="161.00,301.75 155.42,300.95 151.44,298.56 149.05,294.58 148.25,289.00"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="155.25,289.00 155.61,291.52 156.69,293.31 158.48,294.39 161.00,294.75"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="155.25,289.00 155.25,311.00"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="151.75,289.00 151.75,311.00"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="151.75,289.00 150.95,294.58"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="150.95,294.58 148.56,298.56 144.58,300.95 139.00,301.75"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="139.00,294.75 141.52,294.39 143.31,293.31 144.39,291.52 144.75,289.00"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="139.00,294.75 161.00,294.75"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="139.00,298.25 161.00,298.25"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="139.00,298.25 144.58,299.05 148.56,301.44 150.95,305.42 151.75,311.00"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="144.75,461.00 144.39,458.48 143.31,456.69 141.52,455.61 139.00,455.25"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="144.75,461.00 144.75,439.00"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="148.25,461.00 148.25,439.00"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="148.25,461.00 149.05,455.42"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="149.05,455.42 151.44,451.44 155.42,449.05 161.00,448.25"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="161.00,455.25 158.48,455.61 156.69,456.69 155.61,458.48 155.25,461.00"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="161.00,455.25 139.00,455.25"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="161.00,451.75 139.00,451.75"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="161.00,451.75 155.42,450.95 151.44,448.56 149.05,444.58 148.25,439.00"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="155.25,439.00 155.61,441.52 156.69,443.31 158.48,444.39 161.00,444.75"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="155.25,439.00 155.25,461.00"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="151.75,439.00 151.75,461.00"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="151.75,439.00 150.95,444.58"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="150.95,444.58 148.56,448.56 144.58,450.95 139.00,451.75"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="139.00,444.75 141.52,444.39 143.31,443.31 144.39,441.52 144.75,439.00"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="139.00,444.75 161.00,444.75"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="139.00,448.25 161.00,448.25"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="139.00,448.25 144.58,449.05 148.56,451.44 150.95,455.42 151.75,461.00"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="144.75,611.00 144.39,608.48 143.31,606.69 141.52,605.61 139.00,605.25"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="144.75,611.00 144.75,589.00"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="148.25,611.00 148.25,589.00"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="148.25,611.00 149.05,605.42"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="149.05,605.42 151.44,601.44 155.42,599.05 161.00,598.25"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="161.00,605.25 158.48,605.61 156.69,606.69 155.61,608.48 155.25,611.00"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="161.00,605.25 139.00,605.25"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="161.00,601.75 139.00,601.75"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="161.00,601.75 155.42,600.95 151.44,598.56 149.05,594.58 148.25,589.00"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="155.25,589.00 155.61,591.52 156.69,593.31 158.48,594.39 161.00,594.75"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="155.25,589.00 155.25,611.00"/>
        <lane id=":B4_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="151.75,589.00 151.75,611.00"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="151.75,589.00 150.95,594.58"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="150.95,594.58 148.56,598.56 144.58,600.95 139.00,601.75"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="139.00,594.75 141.52,594.39 143.31,593.31 144.39,591.52 144.75,589.00"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="139.00,594.75 161.00,594.75"/>
        <lane id=":B4_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="139.00,598.25 161.00,598.25"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="139.00,598.25 144.58,599.05 148.56,601.44 150.95,605.42 151.75,611.00"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="161.00,755.25 139.00,755.25"/>
        <lane id=":B5_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="161.00,751.75 139.00,751.75"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="161.00,751.75 155.42,750.95"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="155.42,750.95 151.44,748.56 149.05,744.58 148.25,739.00"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="155.25,739.00 155.61,741.52 156.69,743.31 158.48,744.39 161.00,744.75"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="151.75,739.00 150.95,744.58 148.56,748.56 144.58,750.95 139.00,751.75"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="139.00,744.75 141.52,744.39 143.31,743.31 144.39,741.52 144.75,739.00"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="139.00,744.75 161.00,744.75"/>
        <lane id=":B5_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="139.00,748.25 161.00,748.25"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="294.75,11.00 294.39,8.48 293.31,6.69 291.52,5.61 289.00,5.25"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="9.55" length="20.56" width="3.50" shape="298.25,11.00 299.05,5.42 301.44,1.44 305.42,-0.95 311.00,-1.75"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="311.00,5.25 308.48,5.61 306.69,6.69 305.61,8.48 305.25,11.00"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="311.00,5.25 289.00,5.25"/>
        <lane id=":C0_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="311.00,1.75 289.00,1.75"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="289.00,-5.25 311.00,-5.25"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="289.00,-1.75 311.00,-1.75"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="289.00,-1.75 294.58,-0.95"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="294.58,-0.95 298.56,1.44 300.95,5.42 301.75,11.00"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="294.75,161.00 294.39,158.48 293.31,156.69 291.52,155.61 289.00,155.25"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="294.75,161.00 294.75,139.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="298.25,161.00 298.25,139.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="298.25,161.00 299.05,155.42"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="299.05,155.42 301.44,151.44 305.42,149.05 311.00,148.25"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="311.00,155.25 308.48,155.61 306.69,156.69 305.61,158.48 305.25,161.00"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="311.00,155.25 289.00,155.25"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="311.00,151.75 289.00,151.75"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="311.00,151.75 305.42,150.95 301.44,148.56 299.05,144.58 298.25,139.00"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="305.25,139.00 305.61,141.52 306.69,143.31 308.48,144.39 311.00,144.75"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="305.25,139.00 305.25,161.00"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="301.75,139.00 301.75,161.00"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="301.75,139.00 300.95,144.58"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="300.95,144.58 298.56,148.56 294.58,150.95 289.00,151.75"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="289.00,144.75 291.52,144.39 293.31,143.31 294.39,141.52 294.75,139.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="289.00,144.75 311.00,144.75"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="289.00,148.25 311.00,148.25"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="289.00,148.25 294.58,149.05 298.56,151.44 300.95,155.42 301.75,161.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="294.75,311.00 294.39,308.48 293.31,306.69 291.52,305.61 289.00,305.25"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="294.75,311.00 294.75,289.00"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="298.25,311.00 298.25,289.00"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="298.25,311.00 299.05,305.42"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="299.05,305.42 301.44,301.44 305.42,299.05 311.00,298.25"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="311.00,305.25 308.48,305.61 306.69,306.69 305.61,308.48 305.25,311.00"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="311.00,305.25 289.00,305.25"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="311.00,301.75 289.00,301.75"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="311.00,301.75 305.42,300.95 301.44,298.56 299.05,294.58 298.25,289.00"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="305.25,289.00 305.61,291.52 306.69,293.31 308.48,294.39 311.00,294.75"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="305.25,289.00 305.25,311.00"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="301.75,289.00 301.75,311.00"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="301.75,289.00 300.95,294.58"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="300.95,294.58 298.56,298.56 294.58,300.95 289.00,301.75"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="289.00,294.75 291.52,294.39 293.31,293.31 294.39,291.52 294.75,289.00"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="289.00,294.75 311.00,294.75"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="289.00,298.25 311.00,298.25"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="289.00,298.25 294.58,299.05 298.56,301.44 300.95,305.42 301.75,311.00"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="294.75,461.00 294.39,458.48 293.31,456.69 291.52,455.61 289.00,455.25"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="294.75,461.00 294.75,439.00"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="298.25,461.00 298.25,439.00"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="298.25,461.00 299.05,455.42"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="299.05,455.42 301.44,451.44 305.42,449.05 311.00,448.25"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="311.00,455.25 308.48,455.61 306.69,456.69 305.61,458.48 305.25,461.00"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="311.00,455.25 289.00,455.25"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="311.00,451.75 289.00,451.75"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="311.00,451.75 305.42,450.95 301.44,448.56 299.05,444.58 298.25,439.00"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="305.25,439.00 305.61,441.52 306.69,443.31 308.48,444.39 311.00,444.75"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="305.25,439.00 305.25,461.00"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="301.75,439.00 301.75,461.00"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="301.75,439.00 300.95,444.58"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="300.95,444.58 298.56,448.56 294.58,450.95 289.00,451.75"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="289.00,444.75 291.52,444.39 293.31,443.31 294.39,441.52 294.75,439.00"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="289.00,444.75 311.00,444.75"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="289.00,448.25 311.00,448.25"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="289.00,448.25 294.58,449.05 298.56,451.44 300.95,455.42 301.75,461.00"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="294.75,611.00 294.39,608.48 293.31,606.69 291.52,605.61 289.00,605.25"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="294.75,611.00 294.75,589.00"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="298.25,611.00 298.25,589.00"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="298.25,611.00 299.05,605.42"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="299.05,605.42 301.44,601.44 305.42,599.05 311.00,598.25"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="311.00,605.25 308.48,605.61 306.69,606.69 305.61,608.48 305.25,611.00"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="311.00,605.25 289.00,605.25"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="311.00,601.75 289.00,601.75"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="311.00,601.75 305.42,600.95 301.44,598.56 299.05,594.58 298.25,589.00"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="305.25,589.00 305.61,591.52 306.69,593.31 308.48,594.39 311.00,594.75"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="305.25,589.00 305.25,611.00"/>
        <lane id=":C4_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="301.75,589.00 301.75,611.00"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="301.75,589.00 300.95,594.58"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="300.95,594.58 298.56,598.56 294.58,600.95 289.00,601.75"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="289.00,594.75 291.52,594.39 293.31,593.31 294.39,591.52 294.75,589.00"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="289.00,594.75 311.00,594.75"/>
        <lane id=":C4_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="289.00,598.25 311.00,598.25"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="289.00,598.25 294.58,599.05 298.56,601.44 300.95,605.42 301.75,611.00"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="311.00,755.25 289.00,755.25"/>
        <lane id=":C5_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="311.00,751.75 289.00,751.75"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="311.00,751.75 305.42,750.95"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="305.42,750.95 301.44,748.56 299.05,744.58 298.25,739.00"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="305.25,739.00 305.61,741.52 306.69,743.31 308.48,744.39 311.00,744.75"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="301.75,739.00 300.95,744.58 298.56,748.56 294.58,750.95 289.00,751.75"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="289.00,744.75 291.52,744.39 293.31,743.31 294.39,741.52 294.75,739.00"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="289.00,744.75 311.00,744.75"/>
        <lane id=":C5_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="289.00,748.25 311.00,748.25"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,11.00 444.39,8.48 443.31,6.69 441.52,5.61 439.00,5.25"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="9.55" length="20.56" width="3.50" shape="448.25,11.00 449.05,5.42 451.44,1.44 455.42,-0.95 461.00,-1.75"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="461.00,5.25 458.48,5.61 456.69,6.69 455.61,8.48 455.25,11.00"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="461.00,5.25 439.00,5.25"/>
        <lane id=":D0_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="461.00,1.75 439.00,1.75"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="439.00,-5.25 461.00,-5.25"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="439.00,-1.75 461.00,-1.75"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="439.00,-1.75 444.58,-0.95"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="444.58,-0.95 448.56,1.44 450.95,5.42 451.75,11.00"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,161.00 444.39,158.48 443.31,156.69 441.52,155.61 439.00,155.25"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="444.75,161.00 444.75,139.00"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="448.25,161.00 448.25,139.00"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="448.25,161.00 449.05,155.42"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="449.05,155.42 451.44,151.44 455.42,149.05 461.00,148.25"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="461.00,155.25 458.48,155.61 456.69,156.69 455.61,158.48 455.25,161.00"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="461.00,155.25 439.00,155.25"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="461.00,151.75 439.00,151.75"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="461.00,151.75 455.42,150.95 451.44,148.56 449.05,144.58 448.25,139.00"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="455.25,139.00 455.61,141.52 456.69,143.31 458.48,144.39 461.00,144.75"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="455.25,139.00 455.25,161.00"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="451.75,139.00 451.75,161.00"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="451.75,139.00 450.95,144.58"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="450.95,144.58 448.56,148.56 444.58,150.95 439.00,151.75"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="439.00,144.75 441.52,144.39 443.31,143.31 444.39,141.52 444.75,139.00"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="439.00,144.75 461.00,144.75"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="439.00,148.25 461.00,148.25"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="439.00,148.25 444.58,149.05 448.56,151.44 450.95,155.42 451.75,161.00"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,311.00 444.39,308.48 443.31,306.69 441.52,305.61 439.00,305.25"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="444.75,311.00 444.75,289.00"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="448.25,311.00 448.25,289.00"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="448.25,311.00 449.05,305.42"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="449.05,305.42 451.44,301.44 455.42,299.05 461.00,298.25"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="461.00,305.25 458.48,305.61 456.69,306.69 455.61,308.48 455.25,311.00"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="461.00,305.25 439.00,305.25"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="461.00,301.75 439.00,301.75"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="461.00,301.75 455.42,300.95 451.44,298.56 449.05,294.58 448.25,289.00"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="455.25,289.00 455.61,291.52 456.69,293.31 458.48,294.39 461.00,294.75"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="455.25,289.00 455.25,311.00"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="451.75,289.00 451.75,311.00"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="451.75,289.00 450.95,294.58"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="450.95,294.58 448.56,298.56 444.58,300.95 439.00,301.75"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="439.00,294.75 441.52,294.39 443.31,293.31 444.39,291.52 444.75,289.00"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="439.00,294.75 461.00,294.75"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="439.00,298.25 461.00,298.25"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="439.00,298.25 444.58,299.05 448.56,301.44 450.95,305.42 451.75,311.00"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,461.00 444.39,458.48 443.31,456.69 441.52,455.61 439.00,455.25"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="444.75,461.00 444.75,439.00"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="448.25,461.00 448.25,439.00"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="448.25,461.00 449.05,455.42"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="449.05,455.42 451.44,451.44 455.42,449.05 461.00,448.25"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="461.00,455.25 458.48,455.61 456.69,456.69 455.61,458.48 455.25,461.00"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="461.00,455.25 439.00,455.25"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="461.00,451.75 439.00,451.75"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="461.00,451.75 455.42,450.95 451.44,448.56 449.05,444.58 448.25,439.00"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="455.25,439.00 455.61,441.52 456.69,443.31 458.48,444.39 461.00,444.75"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="455.25,439.00 455.25,461.00"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="451.75,439.00 451.75,461.00"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="451.75,439.00 450.95,444.58"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="450.95,444.58 448.56,448.56 444.58,450.95 439.00,451.75"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="439.00,444.75 441.52,444.39 443.31,443.31 444.39,441.52 444.75,439.00"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="439.00,444.75 461.00,444.75"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="439.00,448.25 461.00,448.25"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="439.00,448.25 444.58,449.05 448.56,451.44 450.95,455.42 451.75,461.00"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,611.00 444.39,608.48 443.31,606.69 441.52,605.61 439.00,605.25"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="444.75,611.00 444.75,589.00"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="448.25,611.00 448.25,589.00"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="448.25,611.00 449.05,605.42"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="449.05,605.42 451.44,601.44 455.42,599.05 461.00,598.25"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="461.00,605.25 458.48,605.61 456.69,606.69 455.61,608.48 455.25,611.00"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="461.00,605.25 439.00,605.25"/>
        <lane id=":D4_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="461.00,601.75 439.00,601.75"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="461.00,601.75 455.42,600.95 451.44,598.56 449.05,594.58 448.25,589.00"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="455.25,589.00 455.61,591.52 456.69,593.31 458.48,594.39 461.00,594.75"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="455.25,589.00 455.25,611.00"/>
        <lane id=":D4_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="451.75,589.00 451.75,611.00"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="451.75,589.00 450.95,594.58"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="450.95,594.58 448.56,598.56 444.58,600.95 439.00,601.75"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="439.00,594.75 441.52,594.39 443.31,593.31 444.39,591.52 444.75,589.00"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="439.00,594.75 461.00,594.75"/>
        <lane id=":D4_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="439.00,598.25 461.00,598.25"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="439.00,598.25 444.58,599.05 448.56,601.44 450.95,605.42 451.75,611.00"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="461.00,755.25 439.00,755.25"/>
        <lane id=":D5_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="461.00,751.75 439.00,751.75"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="461.00,751.75 455.42,750.95"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="455.42,750.95 451.44,748.56 449.05,744.58 448.25,739.00"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="455.25,739.00 455.61,741.52 456.69,743.31 458.48,744.39 461.00,744.75"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="451.75,739.00 450.95,744.58 448.56,748.56 444.58,750.95 439.00,751.75"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="439.00,744.75 441.52,744.39 443.31,743.31 444.39,741.52 444.75,739.00"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="439.00,744.75 461.00,744.75"/>
        <lane id=":D5_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="439.00,748.25 461.00,748.25"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="594.75,11.00 594.39,8.48 593.31,6.69 591.52,5.61 589.00,5.25"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="9.55" length="20.56" width="3.50" shape="598.25,11.00 599.05,5.42 601.44,1.44 605.42,-0.95 611.00,-1.75"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="611.00,5.25 608.48,5.61 606.69,6.69 605.61,8.48 605.25,11.00"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="611.00,5.25 589.00,5.25"/>
        <lane id=":E0_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="611.00,1.75 589.00,1.75"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="589.00,-5.25 611.00,-5.25"/>
        <lane id=":E0_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="589.00,-1.75 611.00,-1.75"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="589.00,-1.75 594.58,-0.95"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="594.58,-0.95 598.56,1.44 600.95,5.42 601.75,11.00"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="594.75,161.00 594.39,158.48 593.31,156.69 591.52,155.61 589.00,155.25"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="594.75,161.00 594.75,139.00"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="598.25,161.00 598.25,139.00"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="598.25,161.00 599.05,155.42"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="599.05,155.42 601.44,151.44 605.42,149.05 611.00,148.25"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="611.00,155.25 608.48,155.61 606.69,156.69 605.61,158.48 605.25,161.00"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="611.00,155.25 589.00,155.25"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="611.00,151.75 589.00,151.75"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="611.00,151.75 605.42,150.95 601.44,148.56 599.05,144.58 598.25,139.00"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="605.25,139.00 605.61,141.52 606.69,143.31 608.48,144.39 611.00,144.75"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="605.25,139.00 605.25,161.00"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="601.75,139.00 601.75,161.00"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="601.75,139.00 600.95,144.58"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="600.95,144.58 598.56,148.56 594.58,150.95 589.00,151.75"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="589.00,144.75 591.52,144.39 593.31,143.31 594.39,141.52 594.75,139.00"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="589.00,144.75 611.00,144.75"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="589.00,148.25 611.00,148.25"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="589.00,148.25 594.58,149.05 598.56,151.44 600.95,155.42 601.75,161.00"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="594.75,311.00 594.39,308.48 593.31,306.69 591.52,305.61 589.00,305.25"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="594.75,311.00 594.75,289.00"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="598.25,311.00 598.25,289.00"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="598.25,311.00 599.05,305.42"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="599.05,305.42 601.44,301.44 605.42,299.05 611.00,298.25"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="611.00,305.25 608.48,305.61 606.69,306.69 605.61,308.48 605.25,311.00"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="611.00,305.25 589.00,305.25"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="611.00,301.75 589.00,301.75"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="611.00,301.75 605.42,300.95 601.44,298.56 599.05,294.58 598.25,289.00"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="605.25,289.00 605.61,291.52 606.69,293.31 608.48,294.39 611.00,294.75"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="605.25,289.00 605.25,311.00"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="601.75,289.00 601.75,311.00"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="601.75,289.00 600.95,294.58"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="600.95,294.58 598.56,298.56 594.58,300.95 589.00,301.75"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="589.00,294.75 591.52,294.39 593.31,293.31 594.39,291.52 594.75,289.00"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="589.00,294.75 611.00,294.75"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="589.00,298.25 611.00,298.25"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="589.00,298.25 594.58,299.05 598.56,301.44 600.95,305.42 601.75,311.00"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="594.75,461.00 594.39,458.48 593.31,456.69 591.52,455.61 589.00,455.25"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="594.75,461.00 594.75,439.00"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="598.25,461.00 598.25,439.00"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="598.25,461.00 599.05,455.42"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="599.05,455.42 601.44,451.44 605.42,449.05 611.00,448.25"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="611.00,455.25 608.48,455.61 606.69,456.69 605.61,458.48 605.25,461.00"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="611.00,455.25 589.00,455.25"/>
        <lane id=":E3_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="611.00,451.75 589.00,451.75"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="611.00,451.75 605.42,450.95 601.44,448.56 599.05,444.58 598.25,439.00"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="605.25,439.00 605.61,441.52 606.69,443.31 608.48,444.39 611.00,444.75"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="605.25,439.00 605.25,461.00"/>
        <lane id=":E3_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="601.75,439.00 601.75,461.00"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="601.75,439.00 600.95,444.58"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="600.95,444.58 598.56,448.56 594.58,450.95 589.00,451.75"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="589.00,444.75 591.52,444.39 593.31,443.31 594.39,441.52 594.75,439.00"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="589.00,444.75 611.00,444.75"/>
        <lane id=":E3_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="589.00,448.25 611.00,448.25"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="589.00,448.25 594.58,449.05 598.56,451.44 600.95,455.42 601.75,461.00"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="594.75,611.00 594.39,608.48 593.31,606.69 591.52,605.61 589.00,605.25"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="594.75,611.00 594.75,589.00"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="598.25,611.00 598.25,589.00"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="598.25,611.00 599.05,605.42"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="599.05,605.42 601.44,601.44 605.42,599.05 611.00,598.25"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="611.00,605.25 608.48,605.61 606.69,606.69 605.61,608.48 605.25,611.00"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="611.00,605.25 589.00,605.25"/>
        <lane id=":E4_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="611.00,601.75 589.00,601.75"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="611.00,601.75 605.42,600.95 601.44,598.56 599.05,594.58 598.25,589.00"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="605.25,589.00 605.61,591.52 606.69,593.31 608.48,594.39 611.00,594.75"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="605.25,589.00 605.25,611.00"/>
        <lane id=":E4_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="601.75,589.00 601.75,611.00"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="601.75,589.00 600.95,594.58"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="600.95,594.58 598.56,598.56 594.58,600.95 589.00,601.75"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="589.00,594.75 591.52,594.39 593.31,593.31 594.39,591.52 594.75,589.00"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="589.00,594.75 611.00,594.75"/>
        <lane id=":E4_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="589.00,598.25 611.00,598.25"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="9.55" length="20.56" width="3.50" shape="589.00,598.25 594.58,599.05 598.56,601.44 600.95,605.42 601.75,611.00"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="611.00,755.25 589.00,755.25"/>
        <lane id=":E5_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="611.00,751.75 589.00,751.75"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="611.00,751.75 605.42,750.95"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="605.42,750.95 601.44,748.56 599.05,744.58 598.25,739.00"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="605.25,739.00 605.61,741.52 606.69,743.31 608.48,744.39 611.00,744.75"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="601.75,739.00 600.95,744.58 598.56,748.56 594.58,750.95 589.00,751.75"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="589.00,744.75 591.52,744.39 593.31,743.31 594.39,741.52 594.75,739.00"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="589.00,744.75 611.00,744.75"/>
        <lane id=":E5_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="589.00,748.25 611.00,748.25"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="744.75,7.00 744.64,6.23 744.31,5.69 743.77,5.36 743.00,5.25"/>
        <lane id=":F0_0_1" index="1" speed="6.36" length="8.47" width="3.50" shape="748.25,7.00 747.92,4.70 746.94,3.06 745.30,2.08 743.00,1.75"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="9.37" length="19.76" width="3.50" shape="743.00,-5.25 748.36,-4.48 752.19,-2.19 754.48,1.64 755.25,7.00"/>
        <lane id=":F0_2_1" index="1" speed="8.01" length="14.11" width="3.50" shape="743.00,-1.75 746.83,-1.20 749.56,0.44 751.20,3.17 751.75,7.00"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="744.75,161.00 744.39,158.48 743.31,156.69 741.52,155.61 739.00,155.25"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="744.75,161.00 744.75,139.00"/>
        <lane id=":F1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="748.25,161.00 748.25,139.00"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="755.25,139.00 755.25,161.00"/>
        <lane id=":F1_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="751.75,139.00 751.75,161.00"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="9.55" length="5.63" width="3.50" shape="751.75,139.00 750.95,144.58"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="750.95,144.58 748.56,148.56 744.58,150.95 739.00,151.75"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="739.00,144.75 741.52,144.39 743.31,143.31 744.39,141.52 744.75,139.00"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="739.00,148.25 744.58,149.05 748.56,151.44 750.95,155.42 751.75,161.00"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="744.75,311.00 744.39,308.48 743.31,306.69 741.52,305.61 739.00,305.25"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="744.75,311.00 744.75,289.00"/>
        <lane id=":F2_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="748.25,311.00 748.25,289.00"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="755.25,289.00 755.25,311.00"/>
        <lane id=":F2_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="751.75,289.00 751.75,311.00"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="9.55" length="5.63" width="3.50" shape="751.75,289.00 750.95,294.58"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="750.95,294.58 748.56,298.56 744.58,300.95 739.00,301.75"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="739.00,294.75 741.52,294.39 743.31,293.31 744.39,291.52 744.75,289.00"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="739.00,298.25 744.58,299.05 748.56,301.44 750.95,305.42 751.75,311.00"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="744.75,461.00 744.39,458.48 743.31,456.69 741.52,455.61 739.00,455.25"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="744.75,461.00 744.75,439.00"/>
        <lane id=":F3_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="748.25,461.00 748.25,439.00"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="755.25,439.00 755.25,461.00"/>
        <lane id=":F3_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="751.75,439.00 751.75,461.00"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="9.55" length="5.63" width="3.50" shape="751.75,439.00 750.95,444.58"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="750.95,444.58 748.56,448.56 744.58,450.95 739.00,451.75"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="739.00,444.75 741.52,444.39 743.31,443.31 744.39,441.52 744.75,439.00"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="739.00,448.25 744.58,449.05 748.56,451.44 750.95,455.42 751.75,461.00"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="744.75,611.00 744.39,608.48 743.31,606.69 741.52,605.61 739.00,605.25"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="744.75,611.00 744.75,589.00"/>
        <lane id=":F4_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="748.25,611.00 748.25,589.00"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="755.25,589.00 755.25,611.00"/>
        <lane id=":F4_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="751.75,589.00 751.75,611.00"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" speed="9.55" length="5.63" width="3.50" shape="751.75,589.00 750.95,594.58"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="750.95,594.58 748.56,598.56 744.58,600.95 739.00,601.75"/>
    </edge>
    <edge id=":F4_6" function="internal">
        <lane id=":F4_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="739.00,594.75 741.52,594.39 743.31,593.31 744.39,591.52 744.75,589.00"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="739.00,598.25 744.58,599.05 748.56,601.44 750.95,605.42 751.75,611.00"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="755.25,743.00 754.48,748.36 752.19,752.19 748.36,754.48 743.00,755.25"/>
        <lane id=":F5_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="751.75,743.00 751.20,746.83 749.56,749.56 746.83,751.20 743.00,751.75"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="743.00,744.75 743.77,744.64 744.31,744.31 744.64,743.77 744.75,743.00"/>
        <lane id=":F5_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="743.00,748.25 745.30,747.92 746.94,746.94 747.92,745.30 748.25,743.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="132.00" width="3.50" shape="5.25,7.00 5.25,139.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="132.00" width="3.50" shape="1.75,7.00 1.75,139.00"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="132.00" width="3.50" shape="7.00,-5.25 139.00,-5.25"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="132.00" width="3.50" shape="7.00,-1.75 139.00,-1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="132.00" width="3.50" shape="-5.25,139.00 -5.25,7.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="132.00" width="3.50" shape="-1.75,139.00 -1.75,7.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="5.25,161.00 5.25,289.00"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="1.75,161.00 1.75,289.00"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="11.00,144.75 139.00,144.75"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="11.00,148.25 139.00,148.25"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="-5.25,289.00 -5.25,161.00"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="-1.75,289.00 -1.75,161.00"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="5.25,311.00 5.25,439.00"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="1.75,311.00 1.75,439.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="11.00,294.75 139.00,294.75"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="11.00,298.25 139.00,298.25"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="-5.25,439.00 -5.25,311.00"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="-1.75,439.00 -1.75,311.00"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="5.25,461.00 5.25,589.00"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="1.75,461.00 1.75,589.00"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="11.00,444.75 139.00,444.75"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="11.00,448.25 139.00,448.25"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="-5.25,589.00 -5.25,461.00"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="-1.75,589.00 -1.75,461.00"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="132.00" width="3.50" shape="5.25,611.00 5.25,743.00"/>
        <lane id="A4A5_1" index="1" speed="13.89" length="132.00" width="3.50" shape="1.75,611.00 1.75,743.00"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="11.00,594.75 139.00,594.75"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="11.00,598.25 139.00,598.25"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="132.00" width="3.50" shape="-5.25,743.00 -5.25,611.00"/>
        <lane id="A5A4_1" index="1" speed="13.89" length="132.00" width="3.50" shape="-1.75,743.00 -1.75,611.00"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="-1">
        <lane id="A5B5_0" index="0" speed="13.89" length="132.00" width="3.50" shape="7.00,744.75 139.00,744.75"/>
        <lane id="A5B5_1" index="1" speed="13.89" length="132.00" width="3.50" shape="7.00,748.25 139.00,748.25"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="132.00" width="3.50" shape="139.00,5.25 7.00,5.25"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="132.00" width="3.50" shape="139.00,1.75 7.00,1.75"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="155.25,11.00 155.25,139.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="151.75,11.00 151.75,139.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="161.00,-5.25 289.00,-5.25"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="161.00,-1.75 289.00,-1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="139.00,155.25 11.00,155.25"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="139.00,151.75 11.00,151.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="144.75,139.00 144.75,11.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="148.25,139.00 148.25,11.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="155.25,161.00 155.25,289.00"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="151.75,161.00 151.75,289.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="161.00,144.75 289.00,144.75"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="161.00,148.25 289.00,148.25"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="139.00,305.25 11.00,305.25"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="139.00,301.75 11.00,301.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="144.75,289.00 144.75,161.00"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="148.25,289.00 148.25,161.00"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="155.25,311.00 155.25,439.00"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="151.75,311.00 151.75,439.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="161.00,294.75 289.00,294.75"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="161.00,298.25 289.00,298.25"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="139.00,455.25 11.00,455.25"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="139.00,451.75 11.00,451.75"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="144.75,439.00 144.75,311.00"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="148.25,439.00 148.25,311.00"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="155.25,461.00 155.25,589.00"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="151.75,461.00 151.75,589.00"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="161.00,444.75 289.00,444.75"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="161.00,448.25 289.00,448.25"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="139.00,605.25 11.00,605.25"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="139.00,601.75 11.00,601.75"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="144.75,589.00 144.75,461.00"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="148.25,589.00 148.25,461.00"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="155.25,611.00 155.25,739.00"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="151.75,611.00 151.75,739.00"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="161.00,594.75 289.00,594.75"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="161.00,598.25 289.00,598.25"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="132.00" width="3.50" shape="139.00,755.25 7.00,755.25"/>
        <lane id="B5A5_1" index="1" speed="13.89" length="132.00" width="3.50" shape="139.00,751.75 7.00,751.75"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="144.75,739.00 144.75,611.00"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="148.25,739.00 148.25,611.00"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="161.00,744.75 289.00,744.75"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="161.00,748.25 289.00,748.25"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="289.00,5.25 161.00,5.25"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="289.00,1.75 161.00,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="305.25,11.00 305.25,139.00"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="301.75,11.00 301.75,139.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="311.00,-5.25 439.00,-5.25"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="311.00,-1.75 439.00,-1.75"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="289.00,155.25 161.00,155.25"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="289.00,151.75 161.00,151.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="294.75,139.00 294.75,11.00"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="298.25,139.00 298.25,11.00"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="305.25,161.00 305.25,289.00"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="301.75,161.00 301.75,289.00"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="311.00,144.75 439.00,144.75"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="311.00,148.25 439.00,148.25"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="289.00,305.25 161.00,305.25"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="289.00,301.75 161.00,301.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="294.75,289.00 294.75,161.00"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="298.25,289.00 298.25,161.00"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="305.25,311.00 305.25,439.00"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="301.75,311.00 301.75,439.00"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="311.00,294.75 439.00,294.75"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="311.00,298.25 439.00,298.25"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="289.00,455.25 161.00,455.25"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="289.00,451.75 161.00,451.75"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="294.75,439.00 294.75,311.00"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="298.25,439.00 298.25,311.00"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="305.25,461.00 305.25,589.00"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="301.75,461.00 301.75,589.00"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="311.00,444.75 439.00,444.75"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="311.00,448.25 439.00,448.25"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="289.00,605.25 161.00,605.25"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="289.00,601.75 161.00,601.75"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="294.75,589.00 294.75,461.00"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="298.25,589.00 298.25,461.00"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="305.25,611.00 305.25,739.00"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="301.75,611.00 301.75,739.00"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="311.00,594.75 439.00,594.75"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="311.00,598.25 439.00,598.25"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="289.00,755.25 161.00,755.25"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="289.00,751.75 161.00,751.75"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="294.75,739.00 294.75,611.00"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="298.25,739.00 298.25,611.00"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="311.00,744.75 439.00,744.75"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="311.00,748.25 439.00,748.25"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="439.00,5.25 311.00,5.25"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="439.00,1.75 311.00,1.75"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="455.25,11.00 455.25,139.00"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="451.75,11.00 451.75,139.00"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="461.00,-5.25 589.00,-5.25"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="461.00,-1.75 589.00,-1.75"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="439.00,155.25 311.00,155.25"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="439.00,151.75 311.00,151.75"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="444.75,139.00 444.75,11.00"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="448.25,139.00 448.25,11.00"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="455.25,161.00 455.25,289.00"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="451.75,161.00 451.75,289.00"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="461.00,144.75 589.00,144.75"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="461.00,148.25 589.00,148.25"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="439.00,305.25 311.00,305.25"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="439.00,301.75 311.00,301.75"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="444.75,289.00 444.75,161.00"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="448.25,289.00 448.25,161.00"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="455.25,311.00 455.25,439.00"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="451.75,311.00 451.75,439.00"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="461.00,294.75 589.00,294.75"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="461.00,298.25 589.00,298.25"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="439.00,455.25 311.00,455.25"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="439.00,451.75 311.00,451.75"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="444.75,439.00 444.75,311.00"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="448.25,439.00 448.25,311.00"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="455.25,461.00 455.25,589.00"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="451.75,461.00 451.75,589.00"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="461.00,444.75 589.00,444.75"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="461.00,448.25 589.00,448.25"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="439.00,605.25 311.00,605.25"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="439.00,601.75 311.00,601.75"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="444.75,589.00 444.75,461.00"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="448.25,589.00 448.25,461.00"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="455.25,611.00 455.25,739.00"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="451.75,611.00 451.75,739.00"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="461.00,594.75 589.00,594.75"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="461.00,598.25 589.00,598.25"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="439.00,755.25 311.00,755.25"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="439.00,751.75 311.00,751.75"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="444.75,739.00 444.75,611.00"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="448.25,739.00 448.25,611.00"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="461.00,744.75 589.00,744.75"/>
        <lane id="D5E5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="461.00,748.25 589.00,748.25"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="589.00,5.25 461.00,5.25"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="589.00,1.75 461.00,1.75"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="605.25,11.00 605.25,139.00"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="601.75,11.00 601.75,139.00"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="-1">
        <lane id="E0F0_0" index="0" speed="13.89" length="132.00" width="3.50" shape="611.00,-5.25 743.00,-5.25"/>
        <lane id="E0F0_1" index="1" speed="13.89" length="132.00" width="3.50" shape="611.00,-1.75 743.00,-1.75"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="589.00,155.25 461.00,155.25"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="589.00,151.75 461.00,151.75"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="128.00" width="3.50" shape="594.75,139.00 594.75,11.00"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="128.00" width="3.50" shape="598.25,139.00 598.25,11.00"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="605.25,161.00 605.25,289.00"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="601.75,161.00 601.75,289.00"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="-1">
        <lane id="E1F1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="611.00,144.75 739.00,144.75"/>
        <lane id="E1F1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="611.00,148.25 739.00,148.25"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="589.00,305.25 461.00,305.25"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="589.00,301.75 461.00,301.75"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="594.75,289.00 594.75,161.00"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="598.25,289.00 598.25,161.00"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="605.25,311.00 605.25,439.00"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="601.75,311.00 601.75,439.00"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="611.00,294.75 739.00,294.75"/>
        <lane id="E2F2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="611.00,298.25 739.00,298.25"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="589.00,455.25 461.00,455.25"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="589.00,451.75 461.00,451.75"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="594.75,439.00 594.75,311.00"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="598.25,439.00 598.25,311.00"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="605.25,461.00 605.25,589.00"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="601.75,461.00 601.75,589.00"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="-1">
        <lane id="E3F3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="611.00,444.75 739.00,444.75"/>
        <lane id="E3F3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="611.00,448.25 739.00,448.25"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="589.00,605.25 461.00,605.25"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="589.00,601.75 461.00,601.75"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="594.75,589.00 594.75,461.00"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="598.25,589.00 598.25,461.00"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="605.25,611.00 605.25,739.00"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="601.75,611.00 601.75,739.00"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="611.00,594.75 739.00,594.75"/>
        <lane id="E4F4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="611.00,598.25 739.00,598.25"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="128.00" width="3.50" shape="589.00,755.25 461.00,755.25"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="128.00" width="3.50" shape="589.00,751.75 461.00,751.75"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="594.75,739.00 594.75,611.00"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="598.25,739.00 598.25,611.00"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="-1">
        <lane id="E5F5_0" index="0" speed="13.89" length="132.00" width="3.50" shape="611.00,744.75 743.00,744.75"/>
        <lane id="E5F5_1" index="1" speed="13.89" length="132.00" width="3.50" shape="611.00,748.25 743.00,748.25"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="-1">
        <lane id="F0E0_0" index="0" speed="13.89" length="132.00" width="3.50" shape="743.00,5.25 611.00,5.25"/>
        <lane id="F0E0_1" index="1" speed="13.89" length="132.00" width="3.50" shape="743.00,1.75 611.00,1.75"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="-1">
        <lane id="F0F1_0" index="0" speed="13.89" length="132.00" width="3.50" shape="755.25,7.00 755.25,139.00"/>
        <lane id="F0F1_1" index="1" speed="13.89" length="132.00" width="3.50" shape="751.75,7.00 751.75,139.00"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="739.00,155.25 611.00,155.25"/>
        <lane id="F1E1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="739.00,151.75 611.00,151.75"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="-1">
        <lane id="F1F0_0" index="0" speed="13.89" length="132.00" width="3.50" shape="744.75,139.00 744.75,7.00"/>
        <lane id="F1F0_1" index="1" speed="13.89" length="132.00" width="3.50" shape="748.25,139.00 748.25,7.00"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="-1">
        <lane id="F1F2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="755.25,161.00 755.25,289.00"/>
        <lane id="F1F2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="751.75,161.00 751.75,289.00"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="-1">
        <lane id="F2E2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="739.00,305.25 611.00,305.25"/>
        <lane id="F2E2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="739.00,301.75 611.00,301.75"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="13.89" length="128.00" width="3.50" shape="744.75,289.00 744.75,161.00"/>
        <lane id="F2F1_1" index="1" speed="13.89" length="128.00" width="3.50" shape="748.25,289.00 748.25,161.00"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="-1">
        <lane id="F2F3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="755.25,311.00 755.25,439.00"/>
        <lane id="F2F3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="751.75,311.00 751.75,439.00"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="739.00,455.25 611.00,455.25"/>
        <lane id="F3E3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="739.00,451.75 611.00,451.75"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="13.89" length="128.00" width="3.50" shape="744.75,439.00 744.75,311.00"/>
        <lane id="F3F2_1" index="1" speed="13.89" length="128.00" width="3.50" shape="748.25,439.00 748.25,311.00"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="-1">
        <lane id="F3F4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="755.25,461.00 755.25,589.00"/>
        <lane id="F3F4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="751.75,461.00 751.75,589.00"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="-1">
        <lane id="F4E4_0" index="0" speed="13.89" length="128.00" width="3.50" shape="739.00,605.25 611.00,605.25"/>
        <lane id="F4E4_1" index="1" speed="13.89" length="128.00" width="3.50" shape="739.00,601.75 611.00,601.75"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="13.89" length="128.00" width="3.50" shape="744.75,589.00 744.75,461.00"/>
        <lane id="F4F3_1" index="1" speed="13.89" length="128.00" width="3.50" shape="748.25,589.00 748.25,461.00"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="-1">
        <lane id="F4F5_0" index="0" speed="13.89" length="132.00" width="3.50" shape="755.25,611.00 755.25,743.00"/>
        <lane id="F4F5_1" index="1" speed="13.89" length="132.00" width="3.50" shape="751.75,611.00 751.75,743.00"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="13.89" length="132.00" width="3.50" shape="743.00,755.25 611.00,755.25"/>
        <lane id="F5E5_1" index="1" speed="13.89" length="132.00" width="3.50" shape="743.00,751.75 611.00,751.75"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="13.89" length="132.00" width="3.50" shape="744.75,743.00 744.75,611.00"/>
        <lane id="F5F4_1" index="1" speed="13.89" length="132.00" width="3.50" shape="748.25,743.00 748.25,611.00"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-7.00,7.00 7.00,7.00 7.00,-7.00 2.72,-6.61 -0.78,-5.44 -3.50,-3.50 -5.44,-0.78 -6.61,2.72">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="150.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_8_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1" shape="-7.00,161.00 7.00,161.00 7.44,158.78 8.00,158.00 8.78,157.44 9.78,157.11 11.00,157.00 11.00,143.00 8.78,142.56 8.00,142.00 7.44,141.22 7.11,140.22 7.00,139.00 -7.00,139.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="300.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_8_0 :A2_3_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_6_1" shape="-7.00,311.00 7.00,311.00 7.44,308.78 8.00,308.00 8.78,307.44 9.78,307.11 11.00,307.00 11.00,293.00 8.78,292.56 8.00,292.00 7.44,291.22 7.11,290.22 7.00,289.00 -7.00,289.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="450.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_8_0 :A3_3_0 :A3_4_0 :A3_5_0 :A3_6_0 :A3_6_1" shape="-7.00,461.00 7.00,461.00 7.44,458.78 8.00,458.00 8.78,457.44 9.78,457.11 11.00,457.00 11.00,443.00 8.78,442.56 8.00,442.00 7.44,441.22 7.11,440.22 7.00,439.00 -7.00,439.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="0.00" y="600.00" incLanes="A5A4_0 A5A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_8_0 :A4_3_0 :A4_4_0 :A4_5_0 :A4_6_0 :A4_6_1" shape="-7.00,611.00 7.00,611.00 7.44,608.78 8.00,608.00 8.78,607.44 9.78,607.11 11.00,607.00 11.00,593.00 8.78,592.56 8.00,592.00 7.44,591.22 7.11,590.22 7.00,589.00 -7.00,589.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A5" type="priority" x="0.00" y="750.00" incLanes="B5A5_0 B5A5_1 A4A5_0 A4A5_1" intLanes=":A5_0_0 :A5_0_1 :A5_2_0 :A5_2_1" shape="7.00,757.00 7.00,743.00 -7.00,743.00 -6.61,747.28 -5.44,750.78 -3.50,753.50 -0.78,755.44 2.72,756.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="150.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_3_1 :B0_5_0 :B0_5_1 :B0_8_0" shape="143.00,11.00 157.00,11.00 157.44,8.78 158.00,8.00 158.78,7.44 159.78,7.11 161.00,7.00 161.00,-7.00 139.00,-7.00 139.00,7.00 141.22,7.44 142.00,8.00 142.56,8.78 142.89,9.78">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="150.00" y="150.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_17_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_15_0" shape="143.00,161.00 157.00,161.00 157.44,158.78 158.00,158.00 158.78,157.44 159.78,157.11 161.00,157.00 161.00,143.00 158.78,142.56 158.00,142.00 157.44,141.22 157.11,140.22 157.00,139.00 143.00,139.00 142.56,141.22 142.00,142.00 141.22,142.56 140.22,142.89 139.00,143.00 139.00,157.00 141.22,157.44 142.00,158.00 142.56,158.78 142.89,159.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="150.00" y="300.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_17_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_15_0" shape="143.00,311.00 157.00,311.00 157.44,308.78 158.00,308.00 158.78,307.44 159.78,307.11 161.00,307.00 161.00,293.00 158.78,292.56 158.00,292.00 157.44,291.22 157.11,290.22 157.00,289.00 143.00,289.00 142.56,291.22 142.00,292.00 141.22,292.56 140.22,292.89 139.00,293.00 139.00,307.00 141.22,307.44 142.00,308.00 142.56,308.78 142.89,309.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="150.00" y="450.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_17_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_15_0" shape="143.00,461.00 157.00,461.00 157.44,458.78 158.00,458.00 158.78,457.44 159.78,457.11 161.00,457.00 161.00,443.00 158.78,442.56 158.00,442.00 157.44,441.22 157.11,440.22 157.00,439.00 143.00,439.00 142.56,441.22 142.00,442.00 141.22,442.56 140.22,442.89 139.00,443.00 139.00,457.00 141.22,457.44 142.00,458.00 142.56,458.78 142.89,459.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="150.00" y="600.00" incLanes="B5B4_0 B5B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_17_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_15_0" shape="143.00,611.00 157.00,611.00 157.44,608.78 158.00,608.00 158.78,607.44 159.78,607.11 161.00,607.00 161.00,593.00 158.78,592.56 158.00,592.00 157.44,591.22 157.11,590.22 157.00,589.00 143.00,589.00 142.56,591.22 142.00,592.00 141.22,592.56 140.22,592.89 139.00,593.00 139.00,607.00 141.22,607.44 142.00,608.00 142.56,608.78 142.89,609.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="150.00" y="750.00" incLanes="C5B5_0 C5B5_1 B4B5_0 B4B5_1 A5B5_0 A5B5_1" intLanes=":B5_0_0 :B5_0_1 :B5_8_0 :B5_3_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_6_1" shape="161.00,757.00 161.00,743.00 158.78,742.56 158.00,742.00 157.44,741.22 157.11,740.22 157.00,739.00 143.00,739.00 142.56,741.22 142.00,742.00 141.22,742.56 140.22,742.89 139.00,743.00 139.00,757.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="300.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_3_1 :C0_5_0 :C0_5_1 :C0_8_0" shape="293.00,11.00 307.00,11.00 307.44,8.78 308.00,8.00 308.78,7.44 309.78,7.11 311.00,7.00 311.00,-7.00 289.00,-7.00 289.00,7.00 291.22,7.44 292.00,8.00 292.56,8.78 292.89,9.78">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="300.00" y="150.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_17_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_15_0" shape="293.00,161.00 307.00,161.00 307.44,158.78 308.00,158.00 308.78,157.44 309.78,157.11 311.00,157.00 311.00,143.00 308.78,142.56 308.00,142.00 307.44,141.22 307.11,140.22 307.00,139.00 293.00,139.00 292.56,141.22 292.00,142.00 291.22,142.56 290.22,142.89 289.00,143.00 289.00,157.00 291.22,157.44 292.00,158.00 292.56,158.78 292.89,159.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="300.00" y="300.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_17_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_15_0" shape="293.00,311.00 307.00,311.00 307.44,308.78 308.00,308.00 308.78,307.44 309.78,307.11 311.00,307.00 311.00,293.00 308.78,292.56 308.00,292.00 307.44,291.22 307.11,290.22 307.00,289.00 293.00,289.00 292.56,291.22 292.00,292.00 291.22,292.56 290.22,292.89 289.00,293.00 289.00,307.00 291.22,307.44 292.00,308.00 292.56,308.78 292.89,309.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="300.00" y="450.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_17_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_15_0" shape="293.00,461.00 307.00,461.00 307.44,458.78 308.00,458.00 308.78,457.44 309.78,457.11 311.00,457.00 311.00,443.00 308.78,442.56 308.00,442.00 307.44,441.22 307.11,440.22 307.00,439.00 293.00,439.00 292.56,441.22 292.00,442.00 291.22,442.56 290.22,442.89 289.00,443.00 289.00,457.00 291.22,457.44 292.00,458.00 292.56,458.78 292.89,459.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="300.00" y="600.00" incLanes="C5C4_0 C5C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_16_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_17_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_15_0" shape="293.00,611.00 307.00,611.00 307.44,608.78 308.00,608.00 308.78,607.44 309.78,607.11 311.00,607.00 311.00,593.00 308.78,592.56 308.00,592.00 307.44,591.22 307.11,590.22 307.00,589.00 293.00,589.00 292.56,591.22 292.00,592.00 291.22,592.56 290.22,592.89 289.00,593.00 289.00,607.00 291.22,607.44 292.00,608.00 292.56,608.78 292.89,609.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C5" type="priority" x="300.00" y="750.00" incLanes="D5C5_0 D5C5_1 C4C5_0 C4C5_1 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_0_1 :C5_8_0 :C5_3_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_6_1" shape="311.00,757.00 311.00,743.00 308.78,742.56 308.00,742.00 307.44,741.22 307.11,740.22 307.00,739.00 293.00,739.00 292.56,741.22 292.00,742.00 291.22,742.56 290.22,742.89 289.00,743.00 289.00,757.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="450.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_2_0 :D0_3_0 :D0_3_1 :D0_5_0 :D0_5_1 :D0_8_0" shape="443.00,11.00 457.00,11.00 457.44,8.78 458.00,8.00 458.78,7.44 459.78,7.11 461.00,7.00 461.00,-7.00 439.00,-7.00 439.00,7.00 441.22,7.44 442.00,8.00 442.56,8.78 442.89,9.78">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="D1" type="priority" x="450.00" y="150.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_17_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_15_0" shape="443.00,161.00 457.00,161.00 457.44,158.78 458.00,158.00 458.78,157.44 459.78,157.11 461.00,157.00 461.00,143.00 458.78,142.56 458.00,142.00 457.44,141.22 457.11,140.22 457.00,139.00 443.00,139.00 442.56,141.22 442.00,142.00 441.22,142.56 440.22,142.89 439.00,143.00 439.00,157.00 441.22,157.44 442.00,158.00 442.56,158.78 442.89,159.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="450.00" y="300.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_17_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_15_0" shape="443.00,311.00 457.00,311.00 457.44,308.78 458.00,308.00 458.78,307.44 459.78,307.11 461.00,307.00 461.00,293.00 458.78,292.56 458.00,292.00 457.44,291.22 457.11,290.22 457.00,289.00 443.00,289.00 442.56,291.22 442.00,292.00 441.22,292.56 440.22,292.89 439.00,293.00 439.00,307.00 441.22,307.44 442.00,308.00 442.56,308.78 442.89,309.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="450.00" y="450.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_17_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_15_0" shape="443.00,461.00 457.00,461.00 457.44,458.78 458.00,458.00 458.78,457.44 459.78,457.11 461.00,457.00 461.00,443.00 458.78,442.56 458.00,442.00 457.44,441.22 457.11,440.22 457.00,439.00 443.00,439.00 442.56,441.22 442.00,442.00 441.22,442.56 440.22,442.89 439.00,443.00 439.00,457.00 441.22,457.44 442.00,458.00 442.56,458.78 442.89,459.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="450.00" y="600.00" incLanes="D5D4_0 D5D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_16_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_17_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_15_0" shape="443.00,611.00 457.00,611.00 457.44,608.78 458.00,608.00 458.78,607.44 459.78,607.11 461.00,607.00 461.00,593.00 458.78,592.56 458.00,592.00 457.44,591.22 457.11,590.22 457.00,589.00 443.00,589.00 442.56,591.22 442.00,592.00 441.22,592.56 440.22,592.89 439.00,593.00 439.00,607.00 441.22,607.44 442.00,608.00 442.56,608.78 442.89,609.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D5" type="priority" x="450.00" y="750.00" incLanes="E5D5_0 E5D5_1 D4D5_0 D4D5_1 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_0_1 :D5_8_0 :D5_3_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_6_1" shape="461.00,757.00 461.00,743.00 458.78,742.56 458.00,742.00 457.44,741.22 457.11,740.22 457.00,739.00 443.00,739.00 442.56,741.22 442.00,742.00 441.22,742.56 440.22,742.89 439.00,743.00 439.00,757.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="600.00" y="0.00" incLanes="E1E0_0 E1E0_1 F0E0_0 F0E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_2_0 :E0_3_0 :E0_3_1 :E0_5_0 :E0_5_1 :E0_8_0" shape="593.00,11.00 607.00,11.00 607.44,8.78 608.00,8.00 608.78,7.44 609.78,7.11 611.00,7.00 611.00,-7.00 589.00,-7.00 589.00,7.00 591.22,7.44 592.00,8.00 592.56,8.78 592.89,9.78">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="E1" type="priority" x="600.00" y="150.00" incLanes="E2E1_0 E2E1_1 F1E1_0 F1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_17_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_15_0" shape="593.00,161.00 607.00,161.00 607.44,158.78 608.00,158.00 608.78,157.44 609.78,157.11 611.00,157.00 611.00,143.00 608.78,142.56 608.00,142.00 607.44,141.22 607.11,140.22 607.00,139.00 593.00,139.00 592.56,141.22 592.00,142.00 591.22,142.56 590.22,142.89 589.00,143.00 589.00,157.00 591.22,157.44 592.00,158.00 592.56,158.78 592.89,159.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="600.00" y="300.00" incLanes="E3E2_0 E3E2_1 F2E2_0 F2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_17_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_15_0" shape="593.00,311.00 607.00,311.00 607.44,308.78 608.00,308.00 608.78,307.44 609.78,307.11 611.00,307.00 611.00,293.00 608.78,292.56 608.00,292.00 607.44,291.22 607.11,290.22 607.00,289.00 593.00,289.00 592.56,291.22 592.00,292.00 591.22,292.56 590.22,292.89 589.00,293.00 589.00,307.00 591.22,307.44 592.00,308.00 592.56,308.78 592.89,309.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="600.00" y="450.00" incLanes="E4E3_0 E4E3_1 F3E3_0 F3E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_16_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_17_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_15_0" shape="593.00,461.00 607.00,461.00 607.44,458.78 608.00,458.00 608.78,457.44 609.78,457.11 611.00,457.00 611.00,443.00 608.78,442.56 608.00,442.00 607.44,441.22 607.11,440.22 607.00,439.00 593.00,439.00 592.56,441.22 592.00,442.00 591.22,442.56 590.22,442.89 589.00,443.00 589.00,457.00 591.22,457.44 592.00,458.00 592.56,458.78 592.89,459.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="600.00" y="600.00" incLanes="E5E4_0 E5E4_1 F4E4_0 F4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_16_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_17_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_15_0" shape="593.00,611.00 607.00,611.00 607.44,608.78 608.00,608.00 608.78,607.44 609.78,607.11 611.00,607.00 611.00,593.00 608.78,592.56 608.00,592.00 607.44,591.22 607.11,590.22 607.00,589.00 593.00,589.00 592.56,591.22 592.00,592.00 591.22,592.56 590.22,592.89 589.00,593.00 589.00,607.00 591.22,607.44 592.00,608.00 592.56,608.78 592.89,609.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E5" type="priority" x="600.00" y="750.00" incLanes="F5E5_0 F5E5_1 E4E5_0 E4E5_1 D5E5_0 D5E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_8_0 :E5_3_0 :E5_4_0 :E5_5_0 :E5_6_0 :E5_6_1" shape="611.00,757.00 611.00,743.00 608.78,742.56 608.00,742.00 607.44,741.22 607.11,740.22 607.00,739.00 593.00,739.00 592.56,741.22 592.00,742.00 591.22,742.56 590.22,742.89 589.00,743.00 589.00,757.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="F0" type="priority" x="750.00" y="0.00" incLanes="F1F0_0 F1F0_1 E0F0_0 E0F0_1" intLanes=":F0_0_0 :F0_0_1 :F0_2_0 :F0_2_1" shape="743.00,7.00 757.00,7.00 756.61,2.72 755.44,-0.78 753.50,-3.50 750.78,-5.44 747.28,-6.61 743.00,-7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="F1" type="priority" x="750.00" y="150.00" incLanes="F2F1_0 F2F1_1 F0F1_0 F0F1_1 E1F1_0 E1F1_1" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_3_0 :F1_3_1 :F1_8_0 :F1_6_0 :F1_7_0" shape="743.00,161.00 757.00,161.00 757.00,139.00 743.00,139.00 742.56,141.22 742.00,142.00 741.22,142.56 740.22,142.89 739.00,143.00 739.00,157.00 741.22,157.44 742.00,158.00 742.56,158.78 742.89,159.78">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="F2" type="priority" x="750.00" y="300.00" incLanes="F3F2_0 F3F2_1 F1F2_0 F1F2_1 E2F2_0 E2F2_1" intLanes=":F2_0_0 :F2_1_0 :F2_1_1 :F2_3_0 :F2_3_1 :F2_8_0 :F2_6_0 :F2_7_0" shape="743.00,311.00 757.00,311.00 757.00,289.00 743.00,289.00 742.56,291.22 742.00,292.00 741.22,292.56 740.22,292.89 739.00,293.00 739.00,307.00 741.22,307.44 742.00,308.00 742.56,308.78 742.89,309.78">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="F3" type="priority" x="750.00" y="450.00" incLanes="F4F3_0 F4F3_1 F2F3_0 F2F3_1 E3F3_0 E3F3_1" intLanes=":F3_0_0 :F3_1_0 :F3_1_1 :F3_3_0 :F3_3_1 :F3_8_0 :F3_6_0 :F3_7_0" shape="743.00,461.00 757.00,461.00 757.00,439.00 743.00,439.00 742.56,441.22 742.00,442.00 741.22,442.56 740.22,442.89 739.00,443.00 739.00,457.00 741.22,457.44 742.00,458.00 742.56,458.78 742.89,459.78">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="F4" type="priority" x="750.00" y="600.00" incLanes="F5F4_0 F5F4_1 F3F4_0 F3F4_1 E4F4_0 E4F4_1" intLanes=":F4_0_0 :F4_1_0 :F4_1_1 :F4_3_0 :F4_3_1 :F4_8_0 :F4_6_0 :F4_7_0" shape="743.00,611.00 757.00,611.00 757.00,589.00 743.00,589.00 742.56,591.22 742.00,592.00 741.22,592.56 740.22,592.89 739.00,593.00 739.00,607.00 741.22,607.44 742.00,608.00 742.56,608.78 742.89,609.78">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="F5" type="priority" x="750.00" y="750.00" incLanes="F4F5_0 F4F5_1 E5F5_0 E5F5_1" intLanes=":F5_0_0 :F5_0_1 :F5_2_0 :F5_2_1" shape="757.00,743.00 743.00,743.00 743.00,757.00 747.28,756.61 750.78,755.44 753.50,753.50 755.44,750.78 756.61,747.28">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_8_0" type="internal" x="-0.95" y="155.42" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_6_0 :A1_6_1"/>
    <junction id=":A2_8_0" type="internal" x="-0.95" y="305.42" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_4_0 :A2_6_0 :A2_6_1"/>
    <junction id=":A3_8_0" type="internal" x="-0.95" y="455.42" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_4_0 :A3_6_0 :A3_6_1"/>
    <junction id=":A4_8_0" type="internal" x="-0.95" y="605.42" incLanes=":A4_2_0 A3A4_0 A3A4_1" intLanes=":A4_4_0 :A4_6_0 :A4_6_1"/>
    <junction id=":B0_8_0" type="internal" x="144.58" y="-0.95" incLanes=":B0_7_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_3_1"/>
    <junction id=":B1_16_0" type="internal" x="149.05" y="155.42" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="150.95" y="144.58" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B2_16_0" type="internal" x="149.05" y="305.42" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="150.95" y="294.58" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B3_16_0" type="internal" x="149.05" y="455.42" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="150.95" y="444.58" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B4_16_0" type="internal" x="149.05" y="605.42" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_17_0" type="internal" x="150.95" y="594.58" incLanes=":B4_11_0 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B5_8_0" type="internal" x="155.42" y="750.95" incLanes=":B5_2_0 A5B5_0 A5B5_1" intLanes=":B5_4_0 :B5_6_0 :B5_6_1"/>
    <junction id=":C0_8_0" type="internal" x="294.58" y="-0.95" incLanes=":C0_7_0 D0C0_0 D0C0_1" intLanes=":C0_1_0 :C0_3_0 :C0_3_1"/>
    <junction id=":C1_16_0" type="internal" x="299.05" y="155.42" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="300.95" y="144.58" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C2_16_0" type="internal" x="299.05" y="305.42" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="300.95" y="294.58" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C3_16_0" type="internal" x="299.05" y="455.42" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="300.95" y="444.58" incLanes=":C3_11_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C4_16_0" type="internal" x="299.05" y="605.42" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_17_0" type="internal" x="300.95" y="594.58" incLanes=":C4_11_0 C5C4_0 C5C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C5_8_0" type="internal" x="305.42" y="750.95" incLanes=":C5_2_0 B5C5_0 B5C5_1" intLanes=":C5_4_0 :C5_6_0 :C5_6_1"/>
    <junction id=":D0_8_0" type="internal" x="444.58" y="-0.95" incLanes=":D0_7_0 E0D0_0 E0D0_1" intLanes=":D0_1_0 :D0_3_0 :D0_3_1"/>
    <junction id=":D1_16_0" type="internal" x="449.05" y="155.42" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="450.95" y="144.58" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D2_16_0" type="internal" x="449.05" y="305.42" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="450.95" y="294.58" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D3_16_0" type="internal" x="449.05" y="455.42" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="450.95" y="444.58" incLanes=":D3_11_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D4_16_0" type="internal" x="449.05" y="605.42" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_17_0" type="internal" x="450.95" y="594.58" incLanes=":D4_11_0 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D5_8_0" type="internal" x="455.42" y="750.95" incLanes=":D5_2_0 C5D5_0 C5D5_1" intLanes=":D5_4_0 :D5_6_0 :D5_6_1"/>
    <junction id=":E0_8_0" type="internal" x="594.58" y="-0.95" incLanes=":E0_7_0 F0E0_0 F0E0_1" intLanes=":E0_1_0 :E0_3_0 :E0_3_1"/>
    <junction id=":E1_16_0" type="internal" x="599.05" y="155.42" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="600.95" y="144.58" incLanes=":E1_11_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E2_16_0" type="internal" x="599.05" y="305.42" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="600.95" y="294.58" incLanes=":E2_11_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E3_16_0" type="internal" x="599.05" y="455.42" incLanes=":E3_3_0 E2E3_0 E2E3_1" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_17_0" type="internal" x="600.95" y="444.58" incLanes=":E3_11_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E4_16_0" type="internal" x="599.05" y="605.42" incLanes=":E4_3_0 E3E4_0 E3E4_1" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_17_0" type="internal" x="600.95" y="594.58" incLanes=":E4_11_0 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E5_8_0" type="internal" x="605.42" y="750.95" incLanes=":E5_2_0 D5E5_0 D5E5_1" intLanes=":E5_4_0 :E5_6_0 :E5_6_1"/>
    <junction id=":F1_8_0" type="internal" x="750.95" y="144.58" incLanes=":F1_5_0 F2F1_0 F2F1_1" intLanes=":F1_1_0 :F1_1_1 :F1_7_0"/>
    <junction id=":F2_8_0" type="internal" x="750.95" y="294.58" incLanes=":F2_5_0 F3F2_0 F3F2_1" intLanes=":F2_1_0 :F2_1_1 :F2_7_0"/>
    <junction id=":F3_8_0" type="internal" x="750.95" y="444.58" incLanes=":F3_5_0 F4F3_0 F4F3_1" intLanes=":F3_1_0 :F3_1_1 :F3_7_0"/>
    <junction id=":F4_8_0" type="internal" x="750.95" y="594.58" incLanes=":F4_5_0 F5F4_0 F5F4_1" intLanes=":F4_1_0 :F4_1_1 :F4_7_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_5_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_6_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_6_1" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_5_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_6_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_6_1" dir="s" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" dir="l" state="m"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_5_0" dir="r" state="M"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_6_0" dir="s" state="M"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_6_1" dir="s" state="M"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" dir="s" state="m"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="s" state="M"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" dir="s" state="M"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" dir="l" state="m"/>
    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0" via=":A5_2_0" dir="r" state="M"/>
    <connection from="A4A5" to="A5B5" fromLane="1" toLane="1" via=":A5_2_1" dir="r" state="M"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_12_0" dir="r" state="m"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_13_0" dir="s" state="m"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_1" dir="s" state="m"/>
    <connection from="A4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_15_0" dir="l" state="m"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" dir="s" state="M"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" dir="s" state="M"/>
    <connection from="A5A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_0" dir="l" state="m"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" dir="r" state="M"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" dir="s" state="M"/>
    <connection from="A5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_6_1" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_5_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_5_1" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_4_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_4_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_9_0" dir="s" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_9_1" dir="s" state="M"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_11_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" dir="s" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0" via=":A4_3_0" dir="r" state="m"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_4_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="s" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" dir="s" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_3_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5A5" fromLane="1" toLane="1" via=":B5_4_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_12_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_13_0" dir="s" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_1" dir="s" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from="B5A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" dir="l" state="M"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1" via=":A5_0_1" dir="l" state="M"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" dir="s" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" dir="s" state="M"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" dir="r" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_6_0" dir="s" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_6_1" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_5_0" dir="s" state="M"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_5_1" dir="s" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_7_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_1" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" dir="r" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_9_0" dir="s" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_1" dir="s" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_13_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_1" dir="s" state="m"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_15_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_5_0" dir="s" state="m"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_1" dir="s" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_7_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" dir="s" state="M"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_3_0" dir="r" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_4_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_12_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_13_0" dir="s" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_1" dir="s" state="m"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_15_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" dir="s" state="M"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_0_1" dir="s" state="M"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_2_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" dir="s" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" dir="s" state="M"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_5_0" dir="r" state="M"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_6_0" dir="s" state="M"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_6_1" dir="s" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" dir="r" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" dir="l" state="m"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_5_0" dir="s" state="M"/>
    <connection from="D0E0" to="E0F0" fromLane="1" toLane="1" via=":E0_5_1" dir="s" state="M"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_7_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_1_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_13_0" dir="s" state="m"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_13_1" dir="s" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_15_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" dir="s" state="M"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" dir="r" state="M"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_9_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_1" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_13_0" dir="s" state="m"/>
    <connection from="D2E2" to="E2F2" fromLane="1" toLane="1" via=":E2_13_1" dir="s" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_15_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" dir="s" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" dir="s" state="M"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" dir="r" state="M"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_9_0" dir="s" state="M"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_9_1" dir="s" state="M"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_11_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" dir="r" state="m"/>
    <connection from="D3E3" to="E3F3" fromLane="0" toLane="0" via=":E3_13_0" dir="s" state="m"/>
    <connection from="D3E3" to="E3F3" fromLane="1" toLane="1" via=":E3_13_1" dir="s" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_15_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_4_0" dir="r" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_5_0" dir="s" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_1" dir="s" state="m"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" dir="s" state="M"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_3_0" dir="r" state="m"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_4_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_12_0" dir="r" state="m"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_13_0" dir="s" state="m"/>
    <connection from="D4E4" to="E4F4" fromLane="1" toLane="1" via=":E4_13_1" dir="s" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_15_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" dir="s" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_0_1" dir="s" state="M"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_2_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" dir="r" state="M"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" dir="s" state="M"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" dir="s" state="M"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_5_0" dir="r" state="M"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_6_0" dir="s" state="M"/>
    <connection from="D5E5" to="E5F5" fromLane="1" toLane="1" via=":E5_6_1" dir="s" state="M"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" dir="r" state="M"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_3_0" dir="s" state="M"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_3_1" dir="s" state="M"/>
    <connection from="E0E1" to="E1F1" fromLane="0" toLane="0" via=":E1_8_0" dir="r" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" dir="s" state="M"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" dir="l" state="m"/>
    <connection from="E0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_2_0" dir="l" state="M"/>
    <connection from="E0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_2_1" dir="l" state="M"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" dir="r" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" dir="s" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" dir="s" state="m"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" dir="l" state="m"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="m"/>
    <connection from="E1E0" to="E0F0" fromLane="1" toLane="1" via=":E0_1_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_8_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_9_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_1" dir="s" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" dir="l" state="m"/>
    <connection from="E1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_6_0" dir="r" state="m"/>
    <connection from="E1F1" to="F1F2" fromLane="1" toLane="1" via=":F1_7_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" dir="s" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" dir="s" state="m"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" dir="s" state="M"/>
    <connection from="E2E1" to="E1F1" fromLane="1" toLane="1" via=":E1_3_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3F3" fromLane="0" toLane="0" via=":E3_8_0" dir="r" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_9_0" dir="s" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_1" dir="s" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_11_0" dir="l" state="m"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_6_0" dir="r" state="m"/>
    <connection from="E2F2" to="F2F3" fromLane="1" toLane="1" via=":F2_7_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" dir="r" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" dir="s" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" dir="s" state="m"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" dir="s" state="M"/>
    <connection from="E3E2" to="E2F2" fromLane="1" toLane="1" via=":E2_3_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_8_0" dir="r" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_9_0" dir="s" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_9_1" dir="s" state="M"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_11_0" dir="l" state="m"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_6_0" dir="r" state="m"/>
    <connection from="E3F3" to="F3F4" fromLane="1" toLane="1" via=":F3_7_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_4_0" dir="r" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" dir="s" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_1" dir="s" state="m"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_7_0" dir="l" state="m"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" dir="r" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" dir="s" state="M"/>
    <connection from="E4E3" to="E3F3" fromLane="1" toLane="1" via=":E3_3_0" dir="l" state="m"/>
    <connection from="E4E5" to="E5F5" fromLane="0" toLane="0" via=":E5_3_0" dir="r" state="m"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_4_0" dir="l" state="m"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_6_0" dir="r" state="m"/>
    <connection from="E4F4" to="F4F5" fromLane="1" toLane="1" via=":F4_7_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" dir="s" state="M"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_0_1" dir="s" state="M"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_2_0" dir="l" state="m"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" dir="r" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" dir="s" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" dir="s" state="M"/>
    <connection from="E5E4" to="E4F4" fromLane="1" toLane="1" via=":E4_3_0" dir="l" state="m"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_2_0" dir="r" state="M"/>
    <connection from="E5F5" to="F5F4" fromLane="1" toLane="1" via=":F5_2_1" dir="r" state="M"/>
    <connection from="F0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_2_0" dir="r" state="M"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_3_0" dir="s" state="M"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_3_1" dir="s" state="M"/>
    <connection from="F0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_3_0" dir="s" state="M"/>
    <connection from="F0F1" to="F1F2" fromLane="1" toLane="1" via=":F1_3_1" dir="s" state="M"/>
    <connection from="F0F1" to="F1E1" fromLane="1" toLane="1" via=":F1_5_0" dir="l" state="m"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" dir="r" state="m"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" dir="s" state="m"/>
    <connection from="F1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" dir="s" state="m"/>
    <connection from="F1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" dir="l" state="m"/>
    <connection from="F1F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" dir="r" state="M"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_0_1" dir="r" state="M"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_3_0" dir="s" state="M"/>
    <connection from="F1F2" to="F2F3" fromLane="1" toLane="1" via=":F2_3_1" dir="s" state="M"/>
    <connection from="F1F2" to="F2E2" fromLane="1" toLane="1" via=":F2_5_0" dir="l" state="m"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" dir="r" state="m"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" dir="s" state="m"/>
    <connection from="F2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" dir="s" state="m"/>
    <connection from="F2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" dir="l" state="m"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" dir="r" state="M"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_1_0" dir="s" state="M"/>
    <connection from="F2F1" to="F1F0" fromLane="1" toLane="1" via=":F1_1_1" dir="s" state="M"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_3_0" dir="s" state="M"/>
    <connection from="F2F3" to="F3F4" fromLane="1" toLane="1" via=":F3_3_1" dir="s" state="M"/>
    <connection from="F2F3" to="F3E3" fromLane="1" toLane="1" via=":F3_5_0" dir="l" state="m"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" dir="r" state="m"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" dir="s" state="m"/>
    <connection from="F3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_1" dir="s" state="m"/>
    <connection from="F3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_7_0" dir="l" state="m"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_0_0" dir="r" state="M"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_1_0" dir="s" state="M"/>
    <connection from="F3F2" to="F2F1" fromLane="1" toLane="1" via=":F2_1_1" dir="s" state="M"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_3_0" dir="s" state="M"/>
    <connection from="F3F4" to="F4F5" fromLane="1" toLane="1" via=":F4_3_1" dir="s" state="M"/>
    <connection from="F3F4" to="F4E4" fromLane="1" toLane="1" via=":F4_5_0" dir="l" state="m"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_4_0" dir="r" state="m"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_5_0" dir="s" state="m"/>
    <connection from="F4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_1" dir="s" state="m"/>
    <connection from="F4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_0" dir="l" state="m"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_0_0" dir="r" state="M"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_1_0" dir="s" state="M"/>
    <connection from="F4F3" to="F3F2" fromLane="1" toLane="1" via=":F3_1_1" dir="s" state="M"/>
    <connection from="F4F5" to="F5E5" fromLane="0" toLane="0" via=":F5_0_0" dir="l" state="M"/>
    <connection from="F4F5" to="F5E5" fromLane="1" toLane="1" via=":F5_0_1" dir="l" state="M"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" dir="s" state="M"/>
    <connection from="F5E5" to="E5D5" fromLane="1" toLane="1" via=":E5_0_1" dir="s" state="M"/>
    <connection from="F5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_2_0" dir="l" state="m"/>
    <connection from="F5F4" to="F4E4" fromLane="0" toLane="0" via=":F4_0_0" dir="r" state="M"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_1_0" dir="s" state="M"/>
    <connection from="F5F4" to="F4F3" fromLane="1" toLane="1" via=":F4_1_1" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_8_0" dir="l" state="m"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_5" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_6" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_6" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_8_0" dir="l" state="m"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_5" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_6" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_6" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="1" via=":A4_8_0" dir="l" state="m"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_3" to="A4A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_4" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_5" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_6" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_6" to="A4A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="l" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_2" to="B5B4" fromLane="0" toLane="1" via=":B5_8_0" dir="l" state="m"/>
    <connection from=":B5_8" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="1" via=":C0_8_0" dir="l" state="m"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_2" to="C5C4" fromLane="0" toLane="1" via=":C5_8_0" dir="l" state="m"/>
    <connection from=":C5_8" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_3" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_6" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_6" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="1" via=":D0_8_0" dir="l" state="m"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_16_0" dir="l" state="m"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="1" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_15" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_2" to="D5D4" fromLane="0" toLane="1" via=":D5_8_0" dir="l" state="m"/>
    <connection from=":D5_8" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_3" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_6" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_6" to="D5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0F0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_3" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_3" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_5" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_7" to="E0E1" fromLane="0" toLane="1" via=":E0_8_0" dir="l" state="m"/>
    <connection from=":E0_8" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1F1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2F2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3F3" fromLane="0" toLane="1" via=":E3_16_0" dir="l" state="m"/>
    <connection from=":E3_16" to="E3F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_8" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4F4" fromLane="0" toLane="1" via=":E4_16_0" dir="l" state="m"/>
    <connection from=":E4_16" to="E4F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_8" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="1" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_15" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_2" to="E5E4" fromLane="0" toLane="1" via=":E5_8_0" dir="l" state="m"/>
    <connection from=":E5_8" to="E5E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_3" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_4" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_5" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_6" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_6" to="E5F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_3" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_3" to="F1F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="0" toLane="1" via=":F1_8_0" dir="l" state="m"/>
    <connection from=":F1_8" to="F1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_6" to="F1F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_7" to="F1F2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F2_5" to="F2E2" fromLane="0" toLane="1" via=":F2_8_0" dir="l" state="m"/>
    <connection from=":F2_8" to="F2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F2_6" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_7" to="F2F3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F3_5" to="F3E3" fromLane="0" toLane="1" via=":F3_8_0" dir="l" state="m"/>
    <connection from=":F3_8" to="F3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F3_6" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_7" to="F3F4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_3" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_3" to="F4F5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F4_5" to="F4E4" fromLane="0" toLane="1" via=":F4_8_0" dir="l" state="m"/>
    <connection from=":F4_8" to="F4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_6" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_7" to="F4F5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":F5_2" to="F5F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_2" to="F5F4" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
