<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T03:47:26.703686+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="42"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="200"/>
        <spider.omit-center value="true"/>
    </spider_network>

    <output>
        <output-file value="/tmp/cosim_networks/.curve-r200-l2.20239.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="27.8"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="200.00,199.44" convBoundary="0.00,0.00,400.00,398.88" origBoundary="-200.00,-199.44,200.00,199.44" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="405.20,198.53 405.23,199.07 405.25,199.44 405.23,199.81 405.20,200.35"/>
        <lane id=":B1_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="401.71,198.79 401.73,199.17 401.74,199.44 401.73,199.71 401.71,200.09"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="394.73,199.57 394.73,199.49 394.73,199.44 394.73,199.39 394.73,199.31"/>
        <lane id=":B1_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="398.22,199.83 398.23,199.60 398.24,199.44 398.23,199.28 398.22,199.05"/>
    </edge>
    <edge id=":B10_0" function="internal">
        <lane id=":B10_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="246.55,399.29 246.03,399.45 245.67,399.55 245.30,399.62 244.76,399.70"/>
        <lane id=":B10_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="245.52,395.95 245.15,396.06 244.89,396.13 244.63,396.18 244.24,396.24"/>
    </edge>
    <edge id=":B10_2" function="internal">
        <lane id=":B10_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="243.20,389.32 243.28,389.30 243.33,389.29 243.38,389.28 243.45,389.26"/>
        <lane id=":B10_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="243.72,392.78 243.95,392.74 244.11,392.71 244.26,392.67 244.49,392.60"/>
    </edge>
    <edge id=":B11_0" function="internal">
        <lane id=":B11_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="216.25,403.99 215.71,404.07 215.34,404.11 214.97,404.13 214.43,404.13"/>
        <lane id=":B11_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="215.73,400.53 215.34,400.59 215.08,400.62 214.81,400.63 214.43,400.63"/>
    </edge>
    <edge id=":B11_2" function="internal">
        <lane id=":B11_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="214.43,393.63 214.50,393.63 214.56,393.63 214.61,393.62 214.69,393.61"/>
        <lane id=":B11_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="214.43,397.13 214.66,397.13 214.82,397.12 214.98,397.11 215.21,397.07"/>
    </edge>
    <edge id=":B12_0" function="internal">
        <lane id=":B12_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="185.57,404.13 185.03,404.13 184.66,404.11 184.29,404.07 183.75,403.99"/>
        <lane id=":B12_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="185.57,400.63 185.19,400.63 184.92,400.62 184.66,400.59 184.27,400.53"/>
    </edge>
    <edge id=":B12_2" function="internal">
        <lane id=":B12_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="185.31,393.61 185.39,393.62 185.44,393.63 185.50,393.63 185.57,393.63"/>
        <lane id=":B12_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="184.79,397.07 185.02,397.11 185.18,397.12 185.34,397.13 185.57,397.13"/>
    </edge>
    <edge id=":B13_0" function="internal">
        <lane id=":B13_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="155.24,399.70 154.70,399.62 154.33,399.55 153.97,399.45 153.45,399.29"/>
        <lane id=":B13_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="155.76,396.24 155.37,396.18 155.11,396.13 154.85,396.06 154.48,395.95"/>
    </edge>
    <edge id=":B13_2" function="internal">
        <lane id=":B13_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="156.55,389.26 156.62,389.28 156.67,389.29 156.72,389.30 156.80,389.32"/>
        <lane id=":B13_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="155.51,392.60 155.74,392.67 155.89,392.71 156.05,392.74 156.28,392.78"/>
    </edge>
    <edge id=":B14_0" function="internal">
        <lane id=":B14_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="125.88,390.79 125.36,390.63 125.01,390.50 124.67,390.36 124.18,390.12"/>
        <lane id=":B14_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="126.92,387.45 126.54,387.33 126.29,387.24 126.05,387.14 125.70,386.97"/>
    </edge>
    <edge id=":B14_2" function="internal">
        <lane id=":B14_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="128.74,380.66 128.81,380.70 128.85,380.72 128.90,380.73 128.98,380.76"/>
        <lane id=":B14_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="127.22,383.82 127.43,383.92 127.57,383.98 127.72,384.03 127.95,384.10"/>
    </edge>
    <edge id=":B15_0" function="internal">
        <lane id=":B15_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="98.19,377.61 97.71,377.37 97.38,377.19 97.06,377.00 96.61,376.69"/>
        <lane id=":B15_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="99.71,374.45 99.36,374.28 99.13,374.16 98.90,374.02 98.58,373.80"/>
    </edge>
    <edge id=":B15_2" function="internal">
        <lane id=":B15_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="102.52,368.02 102.59,368.06 102.63,368.09 102.68,368.11 102.75,368.15"/>
        <lane id=":B15_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="100.55,370.91 100.75,371.04 100.88,371.12 101.02,371.20 101.23,371.30"/>
    </edge>
    <edge id=":B16_0" function="internal">
        <lane id=":B16_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="72.78,360.44 72.33,360.13 72.03,359.91 71.74,359.67 71.34,359.30"/>
        <lane id=":B16_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="74.75,357.55 74.43,357.33 74.21,357.17 74.01,357.00 73.73,356.74"/>
    </edge>
    <edge id=":B16_2" function="internal">
        <lane id=":B16_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="78.49,351.60 78.54,351.66 78.58,351.69 78.63,351.72 78.69,351.77"/>
        <lane id=":B16_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="76.11,354.17 76.28,354.33 76.40,354.43 76.53,354.53 76.72,354.66"/>
    </edge>
    <edge id=":B17_0" function="internal">
        <lane id=":B17_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="50.20,339.69 49.81,339.31 49.54,339.05 49.30,338.77 48.96,338.34"/>
        <lane id=":B17_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="52.58,337.12 52.30,336.85 52.11,336.67 51.94,336.46 51.69,336.16"/>
    </edge>
    <edge id=":B17_2" function="internal">
        <lane id=":B17_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="57.17,331.80 57.22,331.86 57.25,331.90 57.29,331.94 57.35,331.99"/>
        <lane id=":B17_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="54.43,333.98 54.58,334.16 54.68,334.28 54.79,334.39 54.97,334.55"/>
    </edge>
    <edge id=":B18_0" function="internal">
        <lane id=":B18_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="30.97,315.78 30.63,315.36 30.41,315.06 30.21,314.74 29.94,314.27"/>
        <lane id=":B18_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="33.71,313.60 33.47,313.30 33.31,313.08 33.17,312.86 32.97,312.52"/>
    </edge>
    <edge id=":B18_2" function="internal">
        <lane id=":B18_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="39.03,309.02 39.07,309.09 39.10,309.13 39.13,309.18 39.18,309.24"/>
        <lane id=":B18_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="36.00,310.77 36.12,310.97 36.21,311.11 36.30,311.24 36.45,311.42"/>
    </edge>
    <edge id=":B19_0" function="internal">
        <lane id=":B19_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="15.53,289.30 15.26,288.83 15.08,288.50 14.93,288.16 14.73,287.65"/>
        <lane id=":B19_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="18.56,287.55 18.36,287.21 18.24,286.98 18.13,286.73 17.99,286.37"/>
    </edge>
    <edge id=":B19_2" function="internal">
        <lane id=":B19_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="24.51,283.81 24.53,283.89 24.56,283.93 24.58,283.98 24.62,284.05"/>
        <lane id=":B19_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="21.25,285.09 21.33,285.31 21.40,285.46 21.47,285.60 21.59,285.80"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="27.80" length="1.58" width="3.50" shape="403.04,229.12 403.00,229.66 402.96,230.03 402.89,230.40 402.77,230.93"/>
        <lane id=":B2_0_1" index="1" speed="27.80" length="1.58" width="3.50" shape="399.55,228.86 399.52,229.24 399.49,229.51 399.44,229.77 399.36,230.15"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="27.80" length="0.53" width="3.50" shape="392.53,228.59 392.55,228.52 392.56,228.46 392.57,228.41 392.57,228.33"/>
        <lane id=":B2_2_1" index="1" speed="27.80" length="0.53" width="3.50" shape="395.95,229.37 396.00,229.14 396.03,228.99 396.05,228.83 396.06,228.59"/>
    </edge>
    <edge id=":B20_0" function="internal">
        <lane id=":B20_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="4.19,260.79 4.00,260.29 3.88,259.94 3.78,259.58 3.66,259.05"/>
        <lane id=":B20_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="7.45,259.52 7.31,259.15 7.22,258.90 7.16,258.65 7.07,258.27"/>
    </edge>
    <edge id=":B20_2" function="internal">
        <lane id=":B20_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="13.89,256.71 13.91,256.79 13.92,256.84 13.94,256.89 13.97,256.96"/>
        <lane id=":B20_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="10.48,257.49 10.53,257.72 10.57,257.87 10.63,258.02 10.71,258.24"/>
    </edge>
    <edge id=":B21_0" function="internal">
        <lane id=":B21_0_0" index="0" speed="27.80" length="1.58" width="3.50" shape="-2.77,230.93 -2.89,230.40 -2.96,230.03 -3.00,229.66 -3.04,229.12"/>
        <lane id=":B21_0_1" index="1" speed="27.80" length="1.58" width="3.50" shape="0.64,230.15 0.56,229.77 0.51,229.51 0.48,229.24 0.45,228.86"/>
    </edge>
    <edge id=":B21_2" function="internal">
        <lane id=":B21_2_0" index="0" speed="27.80" length="0.53" width="3.50" shape="7.43,228.33 7.43,228.41 7.44,228.46 7.45,228.52 7.47,228.59"/>
        <lane id=":B21_2_1" index="1" speed="27.80" length="0.53" width="3.50" shape="3.94,228.59 3.95,228.83 3.97,228.99 4.00,229.14 4.05,229.37"/>
    </edge>
    <edge id=":B22_0" function="internal">
        <lane id=":B22_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="-5.20,200.35 -5.23,199.81 -5.25,199.44 -5.23,199.07 -5.20,198.53"/>
        <lane id=":B22_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="-1.71,200.09 -1.73,199.71 -1.74,199.44 -1.73,199.17 -1.71,198.79"/>
    </edge>
    <edge id=":B22_2" function="internal">
        <lane id=":B22_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="5.27,199.31 5.27,199.39 5.27,199.44 5.27,199.49 5.27,199.57"/>
        <lane id=":B22_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="1.78,199.05 1.77,199.28 1.76,199.44 1.77,199.60 1.78,199.83"/>
    </edge>
    <edge id=":B23_0" function="internal">
        <lane id=":B23_0_0" index="0" speed="27.80" length="0.53" width="3.50" shape="7.47,170.29 7.45,170.36 7.44,170.42 7.43,170.47 7.43,170.55"/>
        <lane id=":B23_0_1" index="1" speed="27.80" length="0.53" width="3.50" shape="4.05,169.51 4.00,169.74 3.97,169.89 3.95,170.05 3.94,170.29"/>
    </edge>
    <edge id=":B23_2" function="internal">
        <lane id=":B23_2_0" index="0" speed="27.80" length="1.58" width="3.50" shape="-3.04,169.76 -3.00,169.22 -2.96,168.85 -2.89,168.48 -2.77,167.95"/>
        <lane id=":B23_2_1" index="1" speed="27.80" length="1.58" width="3.50" shape="0.45,170.02 0.48,169.64 0.51,169.37 0.56,169.11 0.64,168.73"/>
    </edge>
    <edge id=":B24_0" function="internal">
        <lane id=":B24_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="13.97,141.92 13.94,141.99 13.92,142.04 13.91,142.09 13.89,142.17"/>
        <lane id=":B24_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="10.71,140.64 10.63,140.86 10.57,141.01 10.53,141.16 10.48,141.39"/>
    </edge>
    <edge id=":B24_2" function="internal">
        <lane id=":B24_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="3.66,139.83 3.78,139.30 3.88,138.94 4.00,138.59 4.19,138.09"/>
        <lane id=":B24_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="7.07,140.61 7.16,140.23 7.22,139.98 7.31,139.73 7.45,139.36"/>
    </edge>
    <edge id=":B25_0" function="internal">
        <lane id=":B25_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="24.62,114.83 24.58,114.90 24.56,114.95 24.53,114.99 24.51,115.07"/>
        <lane id=":B25_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="21.59,113.08 21.47,113.28 21.40,113.42 21.33,113.57 21.25,113.79"/>
    </edge>
    <edge id=":B25_2" function="internal">
        <lane id=":B25_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="14.73,111.23 14.93,110.72 15.08,110.38 15.26,110.05 15.53,109.58"/>
        <lane id=":B25_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="17.99,112.51 18.13,112.15 18.24,111.90 18.36,111.67 18.56,111.33"/>
    </edge>
    <edge id=":B26_0" function="internal">
        <lane id=":B26_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="39.18,89.64 39.13,89.70 39.10,89.75 39.07,89.79 39.03,89.86"/>
        <lane id=":B26_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="36.45,87.46 36.30,87.64 36.21,87.77 36.12,87.91 36.00,88.11"/>
    </edge>
    <edge id=":B26_2" function="internal">
        <lane id=":B26_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="29.94,84.61 30.21,84.14 30.41,83.82 30.64,83.52 30.97,83.10"/>
        <lane id=":B26_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="32.97,86.36 33.17,86.02 33.31,85.80 33.47,85.58 33.71,85.28"/>
    </edge>
    <edge id=":B27_0" function="internal">
        <lane id=":B27_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="57.35,66.90 57.29,66.95 57.25,66.99 57.22,67.03 57.17,67.09"/>
        <lane id=":B27_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="54.96,64.34 54.79,64.50 54.68,64.61 54.58,64.73 54.43,64.91"/>
    </edge>
    <edge id=":B27_2" function="internal">
        <lane id=":B27_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="48.96,60.55 49.30,60.12 49.54,59.84 49.81,59.58 50.20,59.21"/>
        <lane id=":B27_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="51.70,62.73 51.94,62.43 52.11,62.22 52.30,62.04 52.58,61.77"/>
    </edge>
    <edge id=":B28_0" function="internal">
        <lane id=":B28_0_0" index="0" speed="27.80" length="0.53" width="3.50" shape="78.69,47.11 78.63,47.16 78.58,47.19 78.54,47.22 78.49,47.28"/>
        <lane id=":B28_0_1" index="1" speed="27.80" length="0.53" width="3.50" shape="76.72,44.22 76.53,44.35 76.40,44.45 76.28,44.55 76.10,44.71"/>
    </edge>
    <edge id=":B28_2" function="internal">
        <lane id=":B28_2_0" index="0" speed="27.80" length="1.58" width="3.50" shape="71.34,39.58 71.74,39.21 72.03,38.97 72.33,38.74 72.78,38.43"/>
        <lane id=":B28_2_1" index="1" speed="27.80" length="1.58" width="3.50" shape="73.72,42.15 74.01,41.88 74.21,41.71 74.43,41.55 74.75,41.33"/>
    </edge>
    <edge id=":B29_0" function="internal">
        <lane id=":B29_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="102.75,30.74 102.68,30.78 102.63,30.80 102.59,30.83 102.52,30.87"/>
        <lane id=":B29_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="101.23,27.59 101.02,27.69 100.88,27.77 100.75,27.85 100.55,27.98"/>
    </edge>
    <edge id=":B29_2" function="internal">
        <lane id=":B29_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="96.61,22.20 97.06,21.89 97.38,21.70 97.71,21.52 98.19,21.28"/>
        <lane id=":B29_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="98.58,25.09 98.90,24.87 99.13,24.73 99.36,24.61 99.71,24.44"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="396.34,259.05 396.22,259.58 396.12,259.94 396.00,260.29 395.81,260.79"/>
        <lane id=":B3_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="392.93,258.27 392.84,258.65 392.78,258.90 392.69,259.15 392.55,259.52"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="386.03,256.96 386.06,256.89 386.08,256.84 386.09,256.79 386.11,256.71"/>
        <lane id=":B3_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="389.29,258.24 389.37,258.02 389.43,257.87 389.47,257.72 389.52,257.49"/>
    </edge>
    <edge id=":B30_0" function="internal">
        <lane id=":B30_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="128.98,18.13 128.90,18.16 128.85,18.17 128.81,18.19 128.74,18.23"/>
        <lane id=":B30_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="127.95,14.79 127.72,14.86 127.57,14.91 127.43,14.97 127.22,15.07"/>
    </edge>
    <edge id=":B30_2" function="internal">
        <lane id=":B30_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="124.18,8.77 124.67,8.53 125.01,8.39 125.36,8.26 125.88,8.10"/>
        <lane id=":B30_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="125.70,11.92 126.05,11.75 126.29,11.65 126.54,11.56 126.92,11.44"/>
    </edge>
    <edge id=":B31_0" function="internal">
        <lane id=":B31_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="156.80,9.57 156.72,9.58 156.67,9.60 156.62,9.61 156.55,9.63"/>
        <lane id=":B31_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="156.28,6.11 156.05,6.15 155.89,6.18 155.74,6.22 155.52,6.29"/>
    </edge>
    <edge id=":B31_2" function="internal">
        <lane id=":B31_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="153.45,-0.40 153.97,-0.56 154.33,-0.66 154.70,-0.73 155.23,-0.81"/>
        <lane id=":B31_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="154.48,2.94 154.86,2.83 155.11,2.76 155.37,2.71 155.76,2.65"/>
    </edge>
    <edge id=":B32_0" function="internal">
        <lane id=":B32_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="185.58,5.25 185.50,5.25 185.44,5.25 185.39,5.26 185.31,5.27"/>
        <lane id=":B32_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="185.58,1.75 185.34,1.75 185.18,1.76 185.02,1.77 184.79,1.81"/>
    </edge>
    <edge id=":B32_2" function="internal">
        <lane id=":B32_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="183.75,-5.11 184.29,-5.19 184.66,-5.23 185.03,-5.25 185.58,-5.25"/>
        <lane id=":B32_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="184.27,-1.65 184.65,-1.71 184.92,-1.74 185.19,-1.75 185.58,-1.75"/>
    </edge>
    <edge id=":B33_0" function="internal">
        <lane id=":B33_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="214.69,5.27 214.61,5.26 214.56,5.25 214.50,5.25 214.42,5.25"/>
        <lane id=":B33_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="215.21,1.81 214.98,1.77 214.82,1.76 214.66,1.75 214.42,1.75"/>
    </edge>
    <edge id=":B33_2" function="internal">
        <lane id=":B33_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="214.42,-5.25 214.97,-5.25 215.34,-5.23 215.71,-5.19 216.25,-5.11"/>
        <lane id=":B33_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="214.42,-1.75 214.81,-1.75 215.08,-1.74 215.35,-1.71 215.73,-1.65"/>
    </edge>
    <edge id=":B34_0" function="internal">
        <lane id=":B34_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="243.45,9.63 243.38,9.61 243.33,9.60 243.28,9.58 243.20,9.57"/>
        <lane id=":B34_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="244.48,6.29 244.26,6.22 244.11,6.18 243.95,6.15 243.72,6.11"/>
    </edge>
    <edge id=":B34_2" function="internal">
        <lane id=":B34_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="244.77,-0.81 245.30,-0.73 245.67,-0.66 246.03,-0.56 246.55,-0.40"/>
        <lane id=":B34_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="244.24,2.65 244.63,2.71 244.89,2.76 245.14,2.83 245.52,2.94"/>
    </edge>
    <edge id=":B35_0" function="internal">
        <lane id=":B35_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="271.26,18.23 271.19,18.19 271.15,18.17 271.10,18.16 271.02,18.13"/>
        <lane id=":B35_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="272.78,15.07 272.57,14.97 272.43,14.91 272.28,14.86 272.05,14.79"/>
    </edge>
    <edge id=":B35_2" function="internal">
        <lane id=":B35_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="274.12,8.10 274.64,8.26 274.99,8.39 275.33,8.53 275.82,8.77"/>
        <lane id=":B35_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="273.08,11.44 273.46,11.56 273.71,11.65 273.95,11.75 274.30,11.92"/>
    </edge>
    <edge id=":B36_0" function="internal">
        <lane id=":B36_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="297.48,30.87 297.41,30.83 297.37,30.80 297.32,30.78 297.25,30.74"/>
        <lane id=":B36_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="299.45,27.98 299.25,27.85 299.12,27.77 298.98,27.69 298.77,27.59"/>
    </edge>
    <edge id=":B36_2" function="internal">
        <lane id=":B36_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="301.81,21.28 302.29,21.52 302.62,21.70 302.94,21.89 303.39,22.20"/>
        <lane id=":B36_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="300.29,24.44 300.64,24.61 300.87,24.73 301.10,24.87 301.42,25.09"/>
    </edge>
    <edge id=":B37_0" function="internal">
        <lane id=":B37_0_0" index="0" speed="27.80" length="0.53" width="3.50" shape="321.51,47.28 321.46,47.22 321.42,47.19 321.37,47.16 321.31,47.11"/>
        <lane id=":B37_0_1" index="1" speed="27.80" length="0.53" width="3.50" shape="323.90,44.71 323.72,44.55 323.60,44.45 323.47,44.35 323.28,44.22"/>
    </edge>
    <edge id=":B37_2" function="internal">
        <lane id=":B37_2_0" index="0" speed="27.80" length="1.58" width="3.50" shape="327.22,38.43 327.67,38.74 327.97,38.97 328.26,39.21 328.66,39.58"/>
        <lane id=":B37_2_1" index="1" speed="27.80" length="1.58" width="3.50" shape="325.25,41.33 325.57,41.55 325.79,41.71 325.99,41.88 326.28,42.15"/>
    </edge>
    <edge id=":B38_0" function="internal">
        <lane id=":B38_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="342.83,67.09 342.78,67.03 342.75,66.99 342.71,66.95 342.65,66.90"/>
        <lane id=":B38_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="345.57,64.91 345.42,64.73 345.32,64.61 345.21,64.50 345.04,64.34"/>
    </edge>
    <edge id=":B38_2" function="internal">
        <lane id=":B38_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="349.80,59.21 350.19,59.58 350.46,59.84 350.70,60.12 351.04,60.55"/>
        <lane id=":B38_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="347.42,61.77 347.70,62.04 347.89,62.22 348.06,62.43 348.30,62.73"/>
    </edge>
    <edge id=":B39_0" function="internal">
        <lane id=":B39_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="360.97,89.86 360.93,89.79 360.90,89.75 360.87,89.70 360.82,89.64"/>
        <lane id=":B39_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="364.00,88.11 363.88,87.91 363.79,87.77 363.70,87.64 363.55,87.46"/>
    </edge>
    <edge id=":B39_2" function="internal">
        <lane id=":B39_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="369.03,83.10 369.36,83.52 369.59,83.82 369.79,84.14 370.06,84.61"/>
        <lane id=":B39_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="366.29,85.28 366.53,85.58 366.69,85.80 366.83,86.02 367.03,86.36"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="385.27,287.65 385.07,288.16 384.92,288.50 384.74,288.83 384.47,289.30"/>
        <lane id=":B4_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="382.01,286.37 381.87,286.73 381.76,286.98 381.64,287.21 381.44,287.55"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="375.38,284.05 375.42,283.98 375.44,283.93 375.47,283.89 375.49,283.81"/>
        <lane id=":B4_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="378.41,285.80 378.53,285.60 378.60,285.46 378.67,285.31 378.75,285.09"/>
    </edge>
    <edge id=":B40_0" function="internal">
        <lane id=":B40_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="375.49,115.07 375.47,114.99 375.44,114.95 375.42,114.90 375.38,114.83"/>
        <lane id=":B40_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="378.75,113.79 378.67,113.57 378.60,113.42 378.53,113.28 378.41,113.08"/>
    </edge>
    <edge id=":B40_2" function="internal">
        <lane id=":B40_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="384.47,109.58 384.74,110.05 384.92,110.38 385.07,110.72 385.27,111.23"/>
        <lane id=":B40_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="381.44,111.33 381.64,111.67 381.76,111.90 381.87,112.15 382.01,112.51"/>
    </edge>
    <edge id=":B41_0" function="internal">
        <lane id=":B41_0_0" index="0" speed="27.80" length="0.52" width="3.50" shape="386.11,142.17 386.09,142.09 386.08,142.04 386.06,141.99 386.03,141.92"/>
        <lane id=":B41_0_1" index="1" speed="27.80" length="0.52" width="3.50" shape="389.52,141.39 389.47,141.16 389.43,141.01 389.37,140.86 389.29,140.64"/>
    </edge>
    <edge id=":B41_2" function="internal">
        <lane id=":B41_2_0" index="0" speed="27.80" length="1.57" width="3.50" shape="395.81,138.09 396.00,138.59 396.12,138.94 396.22,139.30 396.34,139.83"/>
        <lane id=":B41_2_1" index="1" speed="27.80" length="1.57" width="3.50" shape="392.55,139.36 392.69,139.73 392.78,139.98 392.84,140.23 392.93,140.61"/>
    </edge>
    <edge id=":B42_0" function="internal">
        <lane id=":B42_0_0" index="0" speed="27.80" length="0.53" width="3.50" shape="392.57,170.55 392.57,170.47 392.56,170.42 392.55,170.36 392.53,170.29"/>
        <lane id=":B42_0_1" index="1" speed="27.80" length="0.53" width="3.50" shape="396.06,170.29 396.05,170.05 396.03,169.89 396.00,169.74 395.95,169.51"/>
    </edge>
    <edge id=":B42_2" function="internal">
        <lane id=":B42_2_0" index="0" speed="27.80" length="1.58" width="3.50" shape="402.77,167.95 402.89,168.48 402.96,168.85 403.00,169.22 403.04,169.76"/>
        <lane id=":B42_2_1" index="1" speed="27.80" length="1.58" width="3.50" shape="399.36,168.73 399.44,169.11 399.49,169.37 399.52,169.64 399.55,170.02"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="370.06,314.27 369.79,314.74 369.59,315.06 369.37,315.36 369.03,315.78"/>
        <lane id=":B5_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="367.03,312.52 366.83,312.86 366.69,313.08 366.53,313.30 366.29,313.60"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="360.82,309.24 360.87,309.18 360.90,309.13 360.93,309.09 360.97,309.02"/>
        <lane id=":B5_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="363.55,311.42 363.70,311.24 363.79,311.11 363.88,310.97 364.00,310.77"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="351.04,338.34 350.70,338.77 350.46,339.05 350.19,339.31 349.80,339.69"/>
        <lane id=":B6_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="348.31,336.16 348.06,336.46 347.89,336.67 347.70,336.85 347.42,337.12"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="342.65,331.99 342.71,331.94 342.75,331.90 342.78,331.86 342.83,331.80"/>
        <lane id=":B6_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="345.03,334.55 345.21,334.39 345.32,334.28 345.42,334.16 345.57,333.98"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="328.66,359.30 328.26,359.67 327.97,359.91 327.67,360.13 327.22,360.44"/>
        <lane id=":B7_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="326.27,356.74 325.99,357.00 325.79,357.17 325.57,357.33 325.25,357.55"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="321.31,351.77 321.37,351.72 321.42,351.69 321.46,351.66 321.51,351.60"/>
        <lane id=":B7_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="323.28,354.66 323.47,354.53 323.60,354.43 323.72,354.33 323.89,354.17"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="303.39,376.69 302.94,377.00 302.62,377.19 302.29,377.37 301.81,377.61"/>
        <lane id=":B8_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="301.42,373.80 301.10,374.02 300.87,374.16 300.64,374.28 300.29,374.45"/>
    </edge>
    <edge id=":B8_2" function="internal">
        <lane id=":B8_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="297.25,368.15 297.32,368.11 297.37,368.09 297.41,368.06 297.48,368.02"/>
        <lane id=":B8_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="298.77,371.30 298.98,371.20 299.12,371.12 299.25,371.04 299.45,370.91"/>
    </edge>
    <edge id=":B9_0" function="internal">
        <lane id=":B9_0_0" index="0" speed="27.80" length="1.57" width="3.50" shape="275.82,390.12 275.33,390.36 274.99,390.50 274.64,390.63 274.12,390.79"/>
        <lane id=":B9_0_1" index="1" speed="27.80" length="1.57" width="3.50" shape="274.30,386.97 273.95,387.14 273.71,387.24 273.46,387.33 273.08,387.45"/>
    </edge>
    <edge id=":B9_2" function="internal">
        <lane id=":B9_2_0" index="0" speed="27.80" length="0.52" width="3.50" shape="271.02,380.76 271.10,380.73 271.15,380.72 271.19,380.70 271.26,380.66"/>
        <lane id=":B9_2_1" index="1" speed="27.80" length="0.52" width="3.50" shape="272.05,384.10 272.28,384.03 272.43,383.98 272.57,383.92 272.78,383.82"/>
    </edge>

    <edge id="B10B11" from="B10" to="B11" priority="-1">
        <lane id="B10B11_0" index="0" speed="27.80" length="28.83" width="3.50" shape="244.76,399.70 216.25,403.99"/>
        <lane id="B10B11_1" index="1" speed="27.80" length="28.83" width="3.50" shape="244.24,396.24 215.73,400.53"/>
    </edge>
    <edge id="B10B9" from="B10" to="B9" priority="-1">
        <lane id="B10B9_0" index="0" speed="27.80" length="28.85" width="3.50" shape="243.45,389.26 271.02,380.76"/>
        <lane id="B10B9_1" index="1" speed="27.80" length="28.85" width="3.50" shape="244.49,392.60 272.05,384.10"/>
    </edge>
    <edge id="B11B10" from="B11" to="B10" priority="-1">
        <lane id="B11B10_0" index="0" speed="27.80" length="28.83" width="3.50" shape="214.69,393.61 243.20,389.32"/>
        <lane id="B11B10_1" index="1" speed="27.80" length="28.83" width="3.50" shape="215.21,397.07 243.72,392.78"/>
    </edge>
    <edge id="B11B12" from="B11" to="B12" priority="-1">
        <lane id="B11B12_0" index="0" speed="27.80" length="28.85" width="3.50" shape="214.43,404.13 185.57,404.13"/>
        <lane id="B11B12_1" index="1" speed="27.80" length="28.85" width="3.50" shape="214.43,400.63 185.57,400.63"/>
    </edge>
    <edge id="B12B11" from="B12" to="B11" priority="-1">
        <lane id="B12B11_0" index="0" speed="27.80" length="28.85" width="3.50" shape="185.57,393.63 214.43,393.63"/>
        <lane id="B12B11_1" index="1" speed="27.80" length="28.85" width="3.50" shape="185.57,397.13 214.43,397.13"/>
    </edge>
    <edge id="B12B13" from="B12" to="B13" priority="-1">
        <lane id="B12B13_0" index="0" speed="27.80" length="28.83" width="3.50" shape="183.75,403.99 155.24,399.70"/>
        <lane id="B12B13_1" index="1" speed="27.80" length="28.83" width="3.50" shape="184.27,400.53 155.76,396.24"/>
    </edge>
    <edge id="B13B12" from="B13" to="B12" priority="-1">
        <lane id="B13B12_0" index="0" speed="27.80" length="28.83" width="3.50" shape="156.80,389.32 185.31,393.61"/>
        <lane id="B13B12_1" index="1" speed="27.80" length="28.83" width="3.50" shape="156.28,392.78 184.79,397.07"/>
    </edge>
    <edge id="B13B14" from="B13" to="B14" priority="-1">
        <lane id="B13B14_0" index="0" speed="27.80" length="28.85" width="3.50" shape="153.45,399.29 125.88,390.79"/>
        <lane id="B13B14_1" index="1" speed="27.80" length="28.85" width="3.50" shape="154.48,395.95 126.92,387.45"/>
    </edge>
    <edge id="B14B13" from="B14" to="B13" priority="-1">
        <lane id="B14B13_0" index="0" speed="27.80" length="28.85" width="3.50" shape="128.98,380.76 156.55,389.26"/>
        <lane id="B14B13_1" index="1" speed="27.80" length="28.85" width="3.50" shape="127.95,384.10 155.51,392.60"/>
    </edge>
    <edge id="B14B15" from="B14" to="B15" priority="-1">
        <lane id="B14B15_0" index="0" speed="27.80" length="28.84" width="3.50" shape="124.18,390.12 98.19,377.61"/>
        <lane id="B14B15_1" index="1" speed="27.80" length="28.84" width="3.50" shape="125.70,386.97 99.71,374.45"/>
    </edge>
    <edge id="B15B14" from="B15" to="B14" priority="-1">
        <lane id="B15B14_0" index="0" speed="27.80" length="28.84" width="3.50" shape="102.75,368.15 128.74,380.66"/>
        <lane id="B15B14_1" index="1" speed="27.80" length="28.84" width="3.50" shape="101.23,371.30 127.22,383.82"/>
    </edge>
    <edge id="B15B16" from="B15" to="B16" priority="-1">
        <lane id="B15B16_0" index="0" speed="27.80" length="28.85" width="3.50" shape="96.61,376.69 72.78,360.44"/>
        <lane id="B15B16_1" index="1" speed="27.80" length="28.85" width="3.50" shape="98.58,373.80 74.75,357.55"/>
    </edge>
    <edge id="B16B15" from="B16" to="B15" priority="-1">
        <lane id="B16B15_0" index="0" speed="27.80" length="28.85" width="3.50" shape="78.69,351.77 102.52,368.02"/>
        <lane id="B16B15_1" index="1" speed="27.80" length="28.85" width="3.50" shape="76.72,354.66 100.55,370.91"/>
    </edge>
    <edge id="B16B17" from="B16" to="B17" priority="-1">
        <lane id="B16B17_0" index="0" speed="27.80" length="28.84" width="3.50" shape="71.34,359.30 50.20,339.69"/>
        <lane id="B16B17_1" index="1" speed="27.80" length="28.84" width="3.50" shape="73.73,356.74 52.58,337.12"/>
    </edge>
    <edge id="B17B16" from="B17" to="B16" priority="-1">
        <lane id="B17B16_0" index="0" speed="27.80" length="28.84" width="3.50" shape="57.35,331.99 78.49,351.60"/>
        <lane id="B17B16_1" index="1" speed="27.80" length="28.84" width="3.50" shape="54.97,334.55 76.11,354.17"/>
    </edge>
    <edge id="B17B18" from="B17" to="B18" priority="-1">
        <lane id="B17B18_0" index="0" speed="27.80" length="28.85" width="3.50" shape="48.96,338.34 30.97,315.78"/>
        <lane id="B17B18_1" index="1" speed="27.80" length="28.85" width="3.50" shape="51.69,336.16 33.71,313.60"/>
    </edge>
    <edge id="B18B17" from="B18" to="B17" priority="-1">
        <lane id="B18B17_0" index="0" speed="27.80" length="28.85" width="3.50" shape="39.18,309.24 57.17,331.80"/>
        <lane id="B18B17_1" index="1" speed="27.80" length="28.85" width="3.50" shape="36.45,311.42 54.43,333.98"/>
    </edge>
    <edge id="B18B19" from="B18" to="B19" priority="-1">
        <lane id="B18B19_0" index="0" speed="27.80" length="28.83" width="3.50" shape="29.94,314.27 15.53,289.30"/>
        <lane id="B18B19_1" index="1" speed="27.80" length="28.83" width="3.50" shape="32.97,312.52 18.56,287.55"/>
    </edge>
    <edge id="B19B18" from="B19" to="B18" priority="-1">
        <lane id="B19B18_0" index="0" speed="27.80" length="28.83" width="3.50" shape="24.62,284.05 39.03,309.02"/>
        <lane id="B19B18_1" index="1" speed="27.80" length="28.83" width="3.50" shape="21.59,285.80 36.00,310.77"/>
    </edge>
    <edge id="B19B20" from="B19" to="B20" priority="-1">
        <lane id="B19B20_0" index="0" speed="27.80" length="28.85" width="3.50" shape="14.73,287.65 4.19,260.79"/>
        <lane id="B19B20_1" index="1" speed="27.80" length="28.85" width="3.50" shape="17.99,286.37 7.45,259.52"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="27.80" length="28.84" width="3.50" shape="405.20,200.35 403.04,229.12"/>
        <lane id="B1B2_1" index="1" speed="27.80" length="28.84" width="3.50" shape="401.71,200.09 399.55,228.86"/>
    </edge>
    <edge id="B1B42" from="B1" to="B42" priority="-1">
        <lane id="B1B42_0" index="0" speed="27.80" length="28.84" width="3.50" shape="394.73,199.31 392.57,170.55"/>
        <lane id="B1B42_1" index="1" speed="27.80" length="28.84" width="3.50" shape="398.22,199.05 396.06,170.29"/>
    </edge>
    <edge id="B20B19" from="B20" to="B19" priority="-1">
        <lane id="B20B19_0" index="0" speed="27.80" length="28.85" width="3.50" shape="13.97,256.96 24.51,283.81"/>
        <lane id="B20B19_1" index="1" speed="27.80" length="28.85" width="3.50" shape="10.71,258.24 21.25,285.09"/>
    </edge>
    <edge id="B20B21" from="B20" to="B21" priority="-1">
        <lane id="B20B21_0" index="0" speed="27.80" length="28.84" width="3.50" shape="3.66,259.05 -2.77,230.93"/>
        <lane id="B20B21_1" index="1" speed="27.80" length="28.84" width="3.50" shape="7.07,258.27 0.64,230.15"/>
    </edge>
    <edge id="B21B20" from="B21" to="B20" priority="-1">
        <lane id="B21B20_0" index="0" speed="27.80" length="28.84" width="3.50" shape="7.47,228.59 13.89,256.71"/>
        <lane id="B21B20_1" index="1" speed="27.80" length="28.84" width="3.50" shape="4.05,229.37 10.48,257.49"/>
    </edge>
    <edge id="B21B22" from="B21" to="B22" priority="-1">
        <lane id="B21B22_0" index="0" speed="27.80" length="28.84" width="3.50" shape="-3.04,229.12 -5.20,200.35"/>
        <lane id="B21B22_1" index="1" speed="27.80" length="28.84" width="3.50" shape="0.45,228.86 -1.71,200.09"/>
    </edge>
    <edge id="B22B21" from="B22" to="B21" priority="-1">
        <lane id="B22B21_0" index="0" speed="27.80" length="28.84" width="3.50" shape="5.27,199.57 7.43,228.33"/>
        <lane id="B22B21_1" index="1" speed="27.80" length="28.84" width="3.50" shape="1.78,199.83 3.94,228.59"/>
    </edge>
    <edge id="B22B23" from="B22" to="B23" priority="-1">
        <lane id="B22B23_0" index="0" speed="27.80" length="28.84" width="3.50" shape="-5.20,198.53 -3.04,169.76"/>
        <lane id="B22B23_1" index="1" speed="27.80" length="28.84" width="3.50" shape="-1.71,198.79 0.45,170.02"/>
    </edge>
    <edge id="B23B22" from="B23" to="B22" priority="-1">
        <lane id="B23B22_0" index="0" speed="27.80" length="28.84" width="3.50" shape="7.43,170.55 5.27,199.31"/>
        <lane id="B23B22_1" index="1" speed="27.80" length="28.84" width="3.50" shape="3.94,170.29 1.78,199.05"/>
    </edge>
    <edge id="B23B24" from="B23" to="B24" priority="-1">
        <lane id="B23B24_0" index="0" speed="27.80" length="28.84" width="3.50" shape="-2.77,167.95 3.66,139.83"/>
        <lane id="B23B24_1" index="1" speed="27.80" length="28.84" width="3.50" shape="0.64,168.73 7.07,140.61"/>
    </edge>
    <edge id="B24B23" from="B24" to="B23" priority="-1">
        <lane id="B24B23_0" index="0" speed="27.80" length="28.84" width="3.50" shape="13.89,142.17 7.47,170.29"/>
        <lane id="B24B23_1" index="1" speed="27.80" length="28.84" width="3.50" shape="10.48,141.39 4.05,169.51"/>
    </edge>
    <edge id="B24B25" from="B24" to="B25" priority="-1">
        <lane id="B24B25_0" index="0" speed="27.80" length="28.85" width="3.50" shape="4.19,138.09 14.73,111.23"/>
        <lane id="B24B25_1" index="1" speed="27.80" length="28.85" width="3.50" shape="7.45,139.36 17.99,112.51"/>
    </edge>
    <edge id="B25B24" from="B25" to="B24" priority="-1">
        <lane id="B25B24_0" index="0" speed="27.80" length="28.85" width="3.50" shape="24.51,115.07 13.97,141.92"/>
        <lane id="B25B24_1" index="1" speed="27.80" length="28.85" width="3.50" shape="21.25,113.79 10.71,140.64"/>
    </edge>
    <edge id="B25B26" from="B25" to="B26" priority="-1">
        <lane id="B25B26_0" index="0" speed="27.80" length="28.83" width="3.50" shape="15.53,109.58 29.94,84.61"/>
        <lane id="B25B26_1" index="1" speed="27.80" length="28.83" width="3.50" shape="18.56,111.33 32.97,86.36"/>
    </edge>
    <edge id="B26B25" from="B26" to="B25" priority="-1">
        <lane id="B26B25_0" index="0" speed="27.80" length="28.83" width="3.50" shape="39.03,89.86 24.62,114.83"/>
        <lane id="B26B25_1" index="1" speed="27.80" length="28.83" width="3.50" shape="36.00,88.11 21.59,113.08"/>
    </edge>
    <edge id="B26B27" from="B26" to="B27" priority="-1">
        <lane id="B26B27_0" index="0" speed="27.80" length="28.84" width="3.50" shape="30.97,83.10 48.96,60.55"/>
        <lane id="B26B27_1" index="1" speed="27.80" length="28.84" width="3.50" shape="33.71,85.28 51.70,62.73"/>
    </edge>
    <edge id="B27B26" from="B27" to="B26" priority="-1">
        <lane id="B27B26_0" index="0" speed="27.80" length="28.84" width="3.50" shape="57.17,67.09 39.18,89.64"/>
        <lane id="B27B26_1" index="1" speed="27.80" length="28.84" width="3.50" shape="54.43,64.91 36.45,87.46"/>
    </edge>
    <edge id="B27B28" from="B27" to="B28" priority="-1">
        <lane id="B27B28_0" index="0" speed="27.80" length="28.85" width="3.50" shape="50.20,59.21 71.34,39.58"/>
        <lane id="B27B28_1" index="1" speed="27.80" length="28.85" width="3.50" shape="52.58,61.77 73.72,42.15"/>
    </edge>
    <edge id="B28B27" from="B28" to="B27" priority="-1">
        <lane id="B28B27_0" index="0" speed="27.80" length="28.85" width="3.50" shape="78.49,47.28 57.35,66.90"/>
        <lane id="B28B27_1" index="1" speed="27.80" length="28.85" width="3.50" shape="76.10,44.71 54.96,64.34"/>
    </edge>
    <edge id="B28B29" from="B28" to="B29" priority="-1">
        <lane id="B28B29_0" index="0" speed="27.80" length="28.84" width="3.50" shape="72.78,38.43 96.61,22.20"/>
        <lane id="B28B29_1" index="1" speed="27.80" length="28.84" width="3.50" shape="74.75,41.33 98.58,25.09"/>
    </edge>
    <edge id="B29B28" from="B29" to="B28" priority="-1">
        <lane id="B29B28_0" index="0" speed="27.80" length="28.84" width="3.50" shape="102.52,30.87 78.69,47.11"/>
        <lane id="B29B28_1" index="1" speed="27.80" length="28.84" width="3.50" shape="100.55,27.98 76.72,44.22"/>
    </edge>
    <edge id="B29B30" from="B29" to="B30" priority="-1">
        <lane id="B29B30_0" index="0" speed="27.80" length="28.84" width="3.50" shape="98.19,21.28 124.18,8.77"/>
        <lane id="B29B30_1" index="1" speed="27.80" length="28.84" width="3.50" shape="99.71,24.44 125.70,11.92"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="27.80" length="28.84" width="3.50" shape="392.57,228.33 394.73,199.57"/>
        <lane id="B2B1_1" index="1" speed="27.80" length="28.84" width="3.50" shape="396.06,228.59 398.22,199.83"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="27.80" length="28.84" width="3.50" shape="402.77,230.93 396.34,259.05"/>
        <lane id="B2B3_1" index="1" speed="27.80" length="28.84" width="3.50" shape="399.36,230.15 392.93,258.27"/>
    </edge>
    <edge id="B30B29" from="B30" to="B29" priority="-1">
        <lane id="B30B29_0" index="0" speed="27.80" length="28.84" width="3.50" shape="128.74,18.23 102.75,30.74"/>
        <lane id="B30B29_1" index="1" speed="27.80" length="28.84" width="3.50" shape="127.22,15.07 101.23,27.59"/>
    </edge>
    <edge id="B30B31" from="B30" to="B31" priority="-1">
        <lane id="B30B31_0" index="0" speed="27.80" length="28.85" width="3.50" shape="125.88,8.10 153.45,-0.40"/>
        <lane id="B30B31_1" index="1" speed="27.80" length="28.85" width="3.50" shape="126.92,11.44 154.48,2.94"/>
    </edge>
    <edge id="B31B30" from="B31" to="B30" priority="-1">
        <lane id="B31B30_0" index="0" speed="27.80" length="28.85" width="3.50" shape="156.55,9.63 128.98,18.13"/>
        <lane id="B31B30_1" index="1" speed="27.80" length="28.85" width="3.50" shape="155.52,6.29 127.95,14.79"/>
    </edge>
    <edge id="B31B32" from="B31" to="B32" priority="-1">
        <lane id="B31B32_0" index="0" speed="27.80" length="28.84" width="3.50" shape="155.23,-0.81 183.75,-5.11"/>
        <lane id="B31B32_1" index="1" speed="27.80" length="28.84" width="3.50" shape="155.76,2.65 184.27,-1.65"/>
    </edge>
    <edge id="B32B31" from="B32" to="B31" priority="-1">
        <lane id="B32B31_0" index="0" speed="27.80" length="28.84" width="3.50" shape="185.31,5.27 156.80,9.57"/>
        <lane id="B32B31_1" index="1" speed="27.80" length="28.84" width="3.50" shape="184.79,1.81 156.28,6.11"/>
    </edge>
    <edge id="B32B33" from="B32" to="B33" priority="-1">
        <lane id="B32B33_0" index="0" speed="27.80" length="28.85" width="3.50" shape="185.58,-5.25 214.42,-5.25"/>
        <lane id="B32B33_1" index="1" speed="27.80" length="28.85" width="3.50" shape="185.58,-1.75 214.42,-1.75"/>
    </edge>
    <edge id="B33B32" from="B33" to="B32" priority="-1">
        <lane id="B33B32_0" index="0" speed="27.80" length="28.85" width="3.50" shape="214.42,5.25 185.58,5.25"/>
        <lane id="B33B32_1" index="1" speed="27.80" length="28.85" width="3.50" shape="214.42,1.75 185.58,1.75"/>
    </edge>
    <edge id="B33B34" from="B33" to="B34" priority="-1">
        <lane id="B33B34_0" index="0" speed="27.80" length="28.84" width="3.50" shape="216.25,-5.11 244.77,-0.81"/>
        <lane id="B33B34_1" index="1" speed="27.80" length="28.84" width="3.50" shape="215.73,-1.65 244.24,2.65"/>
    </edge>
    <edge id="B34B33" from="B34" to="B33" priority="-1">
        <lane id="B34B33_0" index="0" speed="27.80" length="28.84" width="3.50" shape="243.20,9.57 214.69,5.27"/>
        <lane id="B34B33_1" index="1" speed="27.80" length="28.84" width="3.50" shape="243.72,6.11 215.21,1.81"/>
    </edge>
    <edge id="B34B35" from="B34" to="B35" priority="-1">
        <lane id="B34B35_0" index="0" speed="27.80" length="28.85" width="3.50" shape="246.55,-0.40 274.12,8.10"/>
        <lane id="B34B35_1" index="1" speed="27.80" length="28.85" width="3.50" shape="245.52,2.94 273.08,11.44"/>
    </edge>
    <edge id="B35B34" from="B35" to="B34" priority="-1">
        <lane id="B35B34_0" index="0" speed="27.80" length="28.85" width="3.50" shape="271.02,18.13 243.45,9.63"/>
        <lane id="B35B34_1" index="1" speed="27.80" length="28.85" width="3.50" shape="272.05,14.79 244.48,6.29"/>
    </edge>
    <edge id="B35B36" from="B35" to="B36" priority="-1">
        <lane id="B35B36_0" index="0" speed="27.80" length="28.84" width="3.50" shape="275.82,8.77 301.81,21.28"/>
        <lane id="B35B36_1" index="1" speed="27.80" length="28.84" width="3.50" shape="274.30,11.92 300.29,24.44"/>
    </edge>
    <edge id="B36B35" from="B36" to="B35" priority="-1">
        <lane id="B36B35_0" index="0" speed="27.80" length="28.84" width="3.50" shape="297.25,30.74 271.26,18.23"/>
        <lane id="B36B35_1" index="1" speed="27.80" length="28.84" width="3.50" shape="298.77,27.59 272.78,15.07"/>
    </edge>
    <edge id="B36B37" from="B36" to="B37" priority="-1">
        <lane id="B36B37_0" index="0" speed="27.80" length="28.84" width="3.50" shape="303.39,22.20 327.22,38.43"/>
        <lane id="B36B37_1" index="1" speed="27.80" length="28.84" width="3.50" shape="301.42,25.09 325.25,41.33"/>
    </edge>
    <edge id="B37B36" from="B37" to="B36" priority="-1">
        <lane id="B37B36_0" index="0" speed="27.80" length="28.84" width="3.50" shape="321.31,47.11 297.48,30.87"/>
        <lane id="B37B36_1" index="1" speed="27.80" length="28.84" width="3.50" shape="323.28,44.22 299.45,27.98"/>
    </edge>
    <edge id="B37B38" from="B37" to="B38" priority="-1">
        <lane id="B37B38_0" index="0" speed="27.80" length="28.85" width="3.50" shape="328.66,39.58 349.80,59.21"/>
        <lane id="B37B38_1" index="1" speed="27.80" length="28.85" width="3.50" shape="326.28,42.15 347.42,61.77"/>
    </edge>
    <edge id="B38B37" from="B38" to="B37" priority="-1">
        <lane id="B38B37_0" index="0" speed="27.80" length="28.85" width="3.50" shape="342.65,66.90 321.51,47.28"/>
        <lane id="B38B37_1" index="1" speed="27.80" length="28.85" width="3.50" shape="345.04,64.34 323.90,44.71"/>
    </edge>
    <edge id="B38B39" from="B38" to="B39" priority="-1">
        <lane id="B38B39_0" index="0" speed="27.80" length="28.84" width="3.50" shape="351.04,60.55 369.03,83.10"/>
        <lane id="B38B39_1" index="1" speed="27.80" length="28.84" width="3.50" shape="348.30,62.73 366.29,85.28"/>
    </edge>
    <edge id="B39B38" from="B39" to="B38" priority="-1">
        <lane id="B39B38_0" index="0" speed="27.80" length="28.84" width="3.50" shape="360.82,89.64 342.83,67.09"/>
        <lane id="B39B38_1" index="1" speed="27.80" length="28.84" width="3.50" shape="363.55,87.46 345.57,64.91"/>
    </edge>
    <edge id="B39B40" from="B39" to="B40" priority="-1">
        <lane id="B39B40_0" index="0" speed="27.80" length="28.83" width="3.50" shape="370.06,84.61 384.47,109.58"/>
        <lane id="B39B40_1" index="1" speed="27.80" length="28.83" width="3.50" shape="367.03,86.36 381.44,111.33"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="27.80" length="28.84" width="3.50" shape="386.11,256.71 392.53,228.59"/>
        <lane id="B3B2_1" index="1" speed="27.80" length="28.84" width="3.50" shape="389.52,257.49 395.95,229.37"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="27.80" length="28.85" width="3.50" shape="395.81,260.79 385.27,287.65"/>
        <lane id="B3B4_1" index="1" speed="27.80" length="28.85" width="3.50" shape="392.55,259.52 382.01,286.37"/>
    </edge>
    <edge id="B40B39" from="B40" to="B39" priority="-1">
        <lane id="B40B39_0" index="0" speed="27.80" length="28.83" width="3.50" shape="375.38,114.83 360.97,89.86"/>
        <lane id="B40B39_1" index="1" speed="27.80" length="28.83" width="3.50" shape="378.41,113.08 364.00,88.11"/>
    </edge>
    <edge id="B40B41" from="B40" to="B41" priority="-1">
        <lane id="B40B41_0" index="0" speed="27.80" length="28.85" width="3.50" shape="385.27,111.23 395.81,138.09"/>
        <lane id="B40B41_1" index="1" speed="27.80" length="28.85" width="3.50" shape="382.01,112.51 392.55,139.36"/>
    </edge>
    <edge id="B41B40" from="B41" to="B40" priority="-1">
        <lane id="B41B40_0" index="0" speed="27.80" length="28.85" width="3.50" shape="386.03,141.92 375.49,115.07"/>
        <lane id="B41B40_1" index="1" speed="27.80" length="28.85" width="3.50" shape="389.29,140.64 378.75,113.79"/>
    </edge>
    <edge id="B41B42" from="B41" to="B42" priority="-1">
        <lane id="B41B42_0" index="0" speed="27.80" length="28.84" width="3.50" shape="396.34,139.83 402.77,167.95"/>
        <lane id="B41B42_1" index="1" speed="27.80" length="28.84" width="3.50" shape="392.93,140.61 399.36,168.73"/>
    </edge>
    <edge id="B42B1" from="B42" to="B1" priority="-1">
        <lane id="B42B1_0" index="0" speed="27.80" length="28.84" width="3.50" shape="403.04,169.76 405.20,198.53"/>
        <lane id="B42B1_1" index="1" speed="27.80" length="28.84" width="3.50" shape="399.55,170.02 401.71,198.79"/>
    </edge>
    <edge id="B42B41" from="B42" to="B41" priority="-1">
        <lane id="B42B41_0" index="0" speed="27.80" length="28.84" width="3.50" shape="392.53,170.29 386.11,142.17"/>
        <lane id="B42B41_1" index="1" speed="27.80" length="28.84" width="3.50" shape="395.95,169.51 389.52,141.39"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="27.80" length="28.85" width="3.50" shape="375.49,283.81 386.03,256.96"/>
        <lane id="B4B3_1" index="1" speed="27.80" length="28.85" width="3.50" shape="378.75,285.09 389.29,258.24"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="27.80" length="28.83" width="3.50" shape="384.47,289.30 370.06,314.27"/>
        <lane id="B4B5_1" index="1" speed="27.80" length="28.83" width="3.50" shape="381.44,287.55 367.03,312.52"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="27.80" length="28.83" width="3.50" shape="360.97,309.02 375.38,284.05"/>
        <lane id="B5B4_1" index="1" speed="27.80" length="28.83" width="3.50" shape="364.00,310.77 378.41,285.80"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="27.80" length="28.85" width="3.50" shape="369.03,315.78 351.04,338.34"/>
        <lane id="B5B6_1" index="1" speed="27.80" length="28.85" width="3.50" shape="366.29,313.60 348.31,336.16"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="27.80" length="28.85" width="3.50" shape="342.83,331.80 360.82,309.24"/>
        <lane id="B6B5_1" index="1" speed="27.80" length="28.85" width="3.50" shape="345.57,333.98 363.55,311.42"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="27.80" length="28.84" width="3.50" shape="349.80,339.69 328.66,359.30"/>
        <lane id="B6B7_1" index="1" speed="27.80" length="28.84" width="3.50" shape="347.42,337.12 326.27,356.74"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="27.80" length="28.84" width="3.50" shape="321.51,351.60 342.65,331.99"/>
        <lane id="B7B6_1" index="1" speed="27.80" length="28.84" width="3.50" shape="323.89,354.17 345.03,334.55"/>
    </edge>
    <edge id="B7B8" from="B7" to="B8" priority="-1">
        <lane id="B7B8_0" index="0" speed="27.80" length="28.85" width="3.50" shape="327.22,360.44 303.39,376.69"/>
        <lane id="B7B8_1" index="1" speed="27.80" length="28.85" width="3.50" shape="325.25,357.55 301.42,373.80"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="-1">
        <lane id="B8B7_0" index="0" speed="27.80" length="28.85" width="3.50" shape="297.48,368.02 321.31,351.77"/>
        <lane id="B8B7_1" index="1" speed="27.80" length="28.85" width="3.50" shape="299.45,370.91 323.28,354.66"/>
    </edge>
    <edge id="B8B9" from="B8" to="B9" priority="-1">
        <lane id="B8B9_0" index="0" speed="27.80" length="28.84" width="3.50" shape="301.81,377.61 275.82,390.12"/>
        <lane id="B8B9_1" index="1" speed="27.80" length="28.84" width="3.50" shape="300.29,374.45 274.30,386.97"/>
    </edge>
    <edge id="B9B10" from="B9" to="B10" priority="-1">
        <lane id="B9B10_0" index="0" speed="27.80" length="28.85" width="3.50" shape="274.12,390.79 246.55,399.29"/>
        <lane id="B9B10_1" index="1" speed="27.80" length="28.85" width="3.50" shape="273.08,387.45 245.52,395.95"/>
    </edge>
    <edge id="B9B8" from="B9" to="B8" priority="-1">
        <lane id="B9B8_0" index="0" speed="27.80" length="28.84" width="3.50" shape="271.26,380.66 297.25,368.15"/>
        <lane id="B9B8_1" index="1" speed="27.80" length="28.84" width="3.50" shape="272.78,383.82 298.77,371.30"/>
    </edge>

    <junction id="B1" type="priority" x="400.00" y="199.44" incLanes="B42B1_0 B42B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_2_0 :B1_2_1" shape="406.94,198.40 392.98,199.44 406.94,200.48 406.99,199.71 407.00,199.44 406.99,199.17 406.97,198.84">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B10" type="priority" x="244.50" y="394.43" incLanes="B9B10_0 B9B10_1 B11B10_0 B11B10_1" intLanes=":B10_0_0 :B10_0_1 :B10_2_0 :B10_2_1" shape="247.06,400.96 242.94,387.59 245.02,401.43 245.79,401.31 246.06,401.25 246.32,401.19 246.64,401.10">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B11" type="priority" x="214.95" y="398.88" incLanes="B10B11_0 B10B11_1 B12B11_0 B12B11_1" intLanes=":B11_0_0 :B11_0_1 :B11_2_0 :B11_2_1" shape="216.51,405.72 214.43,391.88 214.43,405.88 215.20,405.87 215.47,405.86 215.74,405.83 216.07,405.79">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B12" type="priority" x="185.05" y="398.88" incLanes="B11B12_0 B11B12_1 B13B12_0 B13B12_1" intLanes=":B12_0_0 :B12_0_1 :B12_2_0 :B12_2_1" shape="185.57,405.88 185.57,391.88 183.49,405.72 184.26,405.83 184.53,405.86 184.80,405.87 185.13,405.88">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B13" type="priority" x="155.50" y="394.43" incLanes="B12B13_0 B12B13_1 B14B13_0 B14B13_1" intLanes=":B13_0_0 :B13_0_1 :B13_2_0 :B13_2_1" shape="154.98,401.43 157.06,387.59 152.94,400.96 153.68,401.19 153.94,401.25 154.21,401.31 154.54,401.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B14" type="priority" x="126.93" y="385.62" incLanes="B13B14_0 B13B14_1 B15B14_0 B15B14_1" intLanes=":B14_0_0 :B14_0_1 :B14_2_0 :B14_2_1" shape="125.37,392.46 129.49,379.09 123.42,391.70 124.12,392.03 124.37,392.14 124.63,392.23 124.94,392.33">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B15" type="priority" x="100.00" y="372.65" incLanes="B14B15_0 B14B15_1 B16B15_0 B16B15_1" intLanes=":B15_0_0 :B15_0_1 :B15_2_0 :B15_2_1" shape="97.44,379.18 103.51,366.57 95.62,378.14 96.27,378.57 96.50,378.71 96.74,378.84 97.03,378.99">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B16" type="priority" x="75.30" y="355.81" incLanes="B15B16_0 B15B16_1 B17B16_0 B17B16_1" intLanes=":B16_0_0 :B16_0_1 :B16_2_0 :B16_2_1" shape="71.79,361.89 79.68,350.32 70.15,360.58 70.73,361.11 70.94,361.28 71.15,361.45 71.42,361.64">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B17" type="priority" x="53.39" y="335.48" incLanes="B16B17_0 B16B17_1 B18B17_0 B18B17_1" intLanes=":B17_0_0 :B17_0_1 :B17_2_0 :B17_2_1" shape="49.01,340.97 58.54,330.71 47.59,339.43 48.08,340.04 48.26,340.24 48.45,340.44 48.69,340.66">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B18" type="priority" x="34.75" y="312.10" incLanes="B17B18_0 B17B18_1 B19B18_0 B19B18_1" intLanes=":B18_0_0 :B18_0_1 :B18_2_0 :B18_2_1" shape="29.60,316.87 40.55,308.15 28.43,315.15 28.82,315.81 28.97,316.04 29.12,316.26 29.33,316.52">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B19" type="priority" x="19.81" y="286.22" incLanes="B18B19_0 B18B19_1 B20B19_0 B20B19_1" intLanes=":B19_0_0 :B19_0_1 :B19_2_0 :B19_2_1" shape="14.01,290.17 26.13,283.17 13.10,288.29 13.39,289.01 13.50,289.26 13.63,289.50 13.79,289.79">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="397.77" y="229.25" incLanes="B1B2_0 B1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_2_0 :B2_2_1" shape="404.79,229.25 390.83,228.20 404.48,231.32 404.64,230.56 404.69,230.29 404.73,230.02 404.76,229.69">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B20" type="priority" x="8.89" y="258.39" incLanes="B19B20_0 B19B20_1 B21B20_0 B21B20_1" intLanes=":B20_0_0 :B20_0_1 :B20_2_0 :B20_2_1" shape="2.56,261.43 15.60,256.32 1.95,259.44 2.13,260.19 2.20,260.45 2.29,260.71 2.40,261.02">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B21" type="priority" x="2.23" y="229.25" incLanes="B20B21_0 B20B21_1 B22B21_0 B22B21_1" intLanes=":B21_0_0 :B21_0_1 :B21_2_0 :B21_2_1" shape="-4.48,231.32 9.17,228.20 -4.79,229.25 -4.73,230.02 -4.69,230.29 -4.64,230.56 -4.58,230.89">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B22" type="priority" x="0.00" y="199.44" incLanes="B21B22_0 B21B22_1 B23B22_0 B23B22_1" intLanes=":B22_0_0 :B22_0_1 :B22_2_0 :B22_2_1" shape="-6.94,200.48 7.02,199.44 -6.94,198.40 -6.99,199.17 -7.00,199.44 -6.99,199.71 -6.97,200.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B23" type="priority" x="2.23" y="169.63" incLanes="B24B23_0 B24B23_1 B22B23_0 B22B23_1" intLanes=":B23_0_0 :B23_0_1 :B23_2_0 :B23_2_1" shape="9.17,170.68 -4.48,167.56 -4.64,168.32 -4.69,168.59 -4.73,168.86 -4.76,169.19 -4.79,169.63">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B24" type="priority" x="8.89" y="140.49" incLanes="B25B24_0 B25B24_1 B23B24_0 B23B24_1" intLanes=":B24_0_0 :B24_0_1 :B24_2_0 :B24_2_1" shape="15.60,142.56 2.56,137.45 2.29,138.17 2.20,138.43 2.13,138.69 2.05,139.01 1.95,139.44">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B25" type="priority" x="19.81" y="112.66" incLanes="B26B25_0 B26B25_1 B24B25_0 B24B25_1" intLanes=":B25_0_0 :B25_0_1 :B25_2_0 :B25_2_1" shape="26.13,115.71 14.01,108.71 13.63,109.38 13.50,109.62 13.39,109.87 13.27,110.18 13.10,110.59">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B26" type="priority" x="34.75" y="86.78" incLanes="B27B26_0 B27B26_1 B25B26_0 B25B26_1" intLanes=":B26_0_0 :B26_0_1 :B26_2_0 :B26_2_1" shape="40.55,90.73 29.60,82.00 29.13,82.62 28.97,82.84 28.82,83.07 28.65,83.35 28.43,83.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B27" type="priority" x="53.39" y="63.41" incLanes="B28B27_0 B28B27_1 B26B27_0 B26B27_1" intLanes=":B27_0_0 :B27_0_1 :B27_2_0 :B27_2_1" shape="58.54,68.18 49.01,57.92 48.45,58.45 48.26,58.65 48.08,58.85 47.87,59.11 47.59,59.45">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B28" type="priority" x="75.30" y="43.07" incLanes="B29B28_0 B29B28_1 B27B28_0 B27B28_1" intLanes=":B28_0_0 :B28_0_1 :B28_2_0 :B28_2_1" shape="79.68,48.56 71.79,36.99 71.15,37.43 70.94,37.60 70.73,37.77 70.48,37.99 70.15,38.30">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B29" type="priority" x="100.00" y="26.24" incLanes="B30B29_0 B30B29_1 B28B29_0 B28B29_1" intLanes=":B29_0_0 :B29_0_1 :B29_2_0 :B29_2_1" shape="103.51,32.32 97.43,19.71 96.74,20.05 96.50,20.18 96.27,20.32 95.99,20.50 95.63,20.75">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="391.11" y="258.39" incLanes="B2B3_0 B2B3_1 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_2_1" shape="398.05,259.44 384.40,256.32 397.44,261.43 397.71,260.71 397.80,260.45 397.87,260.19 397.95,259.87">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B30" type="priority" x="126.93" y="13.27" incLanes="B31B30_0 B31B30_1 B29B30_0 B29B30_1" intLanes=":B30_0_0 :B30_0_1 :B30_2_0 :B30_2_1" shape="129.49,19.80 125.37,6.43 124.63,6.66 124.37,6.75 124.12,6.86 123.82,7.00 123.42,7.19">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B31" type="priority" x="155.50" y="4.46" incLanes="B32B31_0 B32B31_1 B30B31_0 B30B31_1" intLanes=":B31_0_0 :B31_0_1 :B31_2_0 :B31_2_1" shape="157.06,11.30 154.97,-2.54 154.21,-2.42 153.94,-2.36 153.68,-2.30 153.36,-2.21 152.94,-2.07">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B32" type="priority" x="185.05" y="0.00" incLanes="B33B32_0 B33B32_1 B31B32_0 B31B32_1" intLanes=":B32_0_0 :B32_0_1 :B32_2_0 :B32_2_1" shape="185.58,7.00 185.58,-7.00 184.80,-6.99 184.53,-6.98 184.26,-6.95 183.93,-6.91 183.49,-6.84">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B33" type="priority" x="214.95" y="0.00" incLanes="B34B33_0 B34B33_1 B32B33_0 B32B33_1" intLanes=":B33_0_0 :B33_0_1 :B33_2_0 :B33_2_1" shape="214.42,7.00 216.51,-6.84 215.74,-6.95 215.47,-6.98 215.20,-6.99 214.87,-7.00 214.42,-7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B34" type="priority" x="244.50" y="4.46" incLanes="B35B34_0 B35B34_1 B33B34_0 B33B34_1" intLanes=":B34_0_0 :B34_0_1 :B34_2_0 :B34_2_1" shape="242.94,11.30 247.06,-2.07 246.32,-2.30 246.06,-2.36 245.79,-2.42 245.47,-2.47 245.03,-2.54">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B35" type="priority" x="273.07" y="13.27" incLanes="B36B35_0 B36B35_1 B34B35_0 B34B35_1" intLanes=":B35_0_0 :B35_0_1 :B35_2_0 :B35_2_1" shape="270.51,19.80 276.58,7.19 275.88,6.86 275.63,6.75 275.37,6.66 275.06,6.56 274.63,6.43">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B36" type="priority" x="300.00" y="26.24" incLanes="B37B36_0 B37B36_1 B35B36_0 B35B36_1" intLanes=":B36_0_0 :B36_0_1 :B36_2_0 :B36_2_1" shape="296.49,32.32 304.37,20.75 303.73,20.32 303.50,20.18 303.26,20.05 302.97,19.90 302.57,19.71">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B37" type="priority" x="324.70" y="43.07" incLanes="B38B37_0 B38B37_1 B36B37_0 B36B37_1" intLanes=":B37_0_0 :B37_0_1 :B37_2_0 :B37_2_1" shape="320.32,48.56 329.85,38.30 329.27,37.77 329.06,37.60 328.85,37.43 328.58,37.24 328.21,36.99">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B38" type="priority" x="346.61" y="63.41" incLanes="B39B38_0 B39B38_1 B37B38_0 B37B38_1" intLanes=":B38_0_0 :B38_0_1 :B38_2_0 :B38_2_1" shape="341.46,68.18 352.41,59.45 351.92,58.85 351.74,58.65 351.55,58.45 351.31,58.23 350.99,57.92">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B39" type="priority" x="365.25" y="86.78" incLanes="B40B39_0 B40B39_1 B38B39_0 B38B39_1" intLanes=":B39_0_0 :B39_0_1 :B39_2_0 :B39_2_1" shape="359.45,90.73 371.57,83.74 371.18,83.07 371.03,82.84 370.87,82.62 370.67,82.35 370.40,82.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="380.19" y="286.22" incLanes="B3B4_0 B3B4_1 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_2_0 :B4_2_1" shape="386.90,288.29 373.87,283.17 385.99,290.17 386.37,289.50 386.50,289.26 386.61,289.01 386.73,288.70">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B40" type="priority" x="380.19" y="112.66" incLanes="B41B40_0 B41B40_1 B39B40_0 B39B40_1" intLanes=":B40_0_0 :B40_0_1 :B40_2_0 :B40_2_1" shape="373.87,115.71 386.90,110.59 386.61,109.87 386.50,109.62 386.37,109.38 386.21,109.09 385.99,108.71">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B41" type="priority" x="391.11" y="140.49" incLanes="B42B41_0 B42B41_1 B40B41_0 B40B41_1" intLanes=":B41_0_0 :B41_0_1 :B41_2_0 :B41_2_1" shape="384.40,142.56 398.05,139.44 397.87,138.69 397.80,138.43 397.71,138.17 397.60,137.86 397.44,137.45">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B42" type="priority" x="397.77" y="169.63" incLanes="B1B42_0 B1B42_1 B41B42_0 B41B42_1" intLanes=":B42_0_0 :B42_0_1 :B42_2_0 :B42_2_1" shape="390.83,170.68 404.79,169.63 404.73,168.86 404.69,168.59 404.64,168.32 404.58,167.99 404.48,167.56">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="365.25" y="312.10" incLanes="B4B5_0 B4B5_1 B6B5_0 B6B5_1" intLanes=":B5_0_0 :B5_0_1 :B5_2_0 :B5_2_1" shape="371.57,315.15 359.45,308.15 370.40,316.87 370.88,316.26 371.03,316.04 371.18,315.81 371.35,315.53">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="346.61" y="335.48" incLanes="B5B6_0 B5B6_1 B7B6_0 B7B6_1" intLanes=":B6_0_0 :B6_0_1 :B6_2_0 :B6_2_1" shape="352.41,339.43 341.46,330.71 350.99,340.97 351.55,340.44 351.74,340.24 351.92,340.04 352.13,339.78">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B7" type="priority" x="324.70" y="355.81" incLanes="B6B7_0 B6B7_1 B8B7_0 B8B7_1" intLanes=":B7_0_0 :B7_0_1 :B7_2_0 :B7_2_1" shape="329.85,360.58 320.32,350.32 328.21,361.89 328.85,361.45 329.06,361.28 329.27,361.11 329.52,360.89">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B8" type="priority" x="300.00" y="372.65" incLanes="B7B8_0 B7B8_1 B9B8_0 B9B8_1" intLanes=":B8_0_0 :B8_0_1 :B8_2_0 :B8_2_1" shape="304.38,378.14 296.49,366.57 302.56,379.18 303.26,378.84 303.50,378.71 303.73,378.57 304.01,378.39">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B9" type="priority" x="273.07" y="385.62" incLanes="B8B9_0 B8B9_1 B10B9_0 B10B9_1" intLanes=":B9_0_0 :B9_0_1 :B9_2_0 :B9_2_1" shape="276.58,391.70 270.51,379.09 274.63,392.46 275.37,392.23 275.63,392.14 275.88,392.03 276.18,391.89">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <connection from="B10B11" to="B11B12" fromLane="0" toLane="0" via=":B11_0_0" dir="s" state="M"/>
    <connection from="B10B11" to="B11B12" fromLane="1" toLane="1" via=":B11_0_1" dir="s" state="M"/>
    <connection from="B10B9" to="B9B8" fromLane="0" toLane="0" via=":B9_2_0" dir="s" state="M"/>
    <connection from="B10B9" to="B9B8" fromLane="1" toLane="1" via=":B9_2_1" dir="s" state="M"/>
    <connection from="B11B10" to="B10B9" fromLane="0" toLane="0" via=":B10_2_0" dir="s" state="M"/>
    <connection from="B11B10" to="B10B9" fromLane="1" toLane="1" via=":B10_2_1" dir="s" state="M"/>
    <connection from="B11B12" to="B12B13" fromLane="0" toLane="0" via=":B12_0_0" dir="s" state="M"/>
    <connection from="B11B12" to="B12B13" fromLane="1" toLane="1" via=":B12_0_1" dir="s" state="M"/>
    <connection from="B12B11" to="B11B10" fromLane="0" toLane="0" via=":B11_2_0" dir="s" state="M"/>
    <connection from="B12B11" to="B11B10" fromLane="1" toLane="1" via=":B11_2_1" dir="s" state="M"/>
    <connection from="B12B13" to="B13B14" fromLane="0" toLane="0" via=":B13_0_0" dir="s" state="M"/>
    <connection from="B12B13" to="B13B14" fromLane="1" toLane="1" via=":B13_0_1" dir="s" state="M"/>
    <connection from="B13B12" to="B12B11" fromLane="0" toLane="0" via=":B12_2_0" dir="s" state="M"/>
    <connection from="B13B12" to="B12B11" fromLane="1" toLane="1" via=":B12_2_1" dir="s" state="M"/>
    <connection from="B13B14" to="B14B15" fromLane="0" toLane="0" via=":B14_0_0" dir="s" state="M"/>
    <connection from="B13B14" to="B14B15" fromLane="1" toLane="1" via=":B14_0_1" dir="s" state="M"/>
    <connection from="B14B13" to="B13B12" fromLane="0" toLane="0" via=":B13_2_0" dir="s" state="M"/>
    <connection from="B14B13" to="B13B12" fromLane="1" toLane="1" via=":B13_2_1" dir="s" state="M"/>
    <connection from="B14B15" to="B15B16" fromLane="0" toLane="0" via=":B15_0_0" dir="s" state="M"/>
    <connection from="B14B15" to="B15B16" fromLane="1" toLane="1" via=":B15_0_1" dir="s" state="M"/>
    <connection from="B15B14" to="B14B13" fromLane="0" toLane="0" via=":B14_2_0" dir="s" state="M"/>
    <connection from="B15B14" to="B14B13" fromLane="1" toLane="1" via=":B14_2_1" dir="s" state="M"/>
    <connection from="B15B16" to="B16B17" fromLane="0" toLane="0" via=":B16_0_0" dir="s" state="M"/>
    <connection from="B15B16" to="B16B17" fromLane="1" toLane="1" via=":B16_0_1" dir="s" state="M"/>
    <connection from="B16B15" to="B15B14" fromLane="0" toLane="0" via=":B15_2_0" dir="s" state="M"/>
    <connection from="B16B15" to="B15B14" fromLane="1" toLane="1" via=":B15_2_1" dir="s" state="M"/>
    <connection from="B16B17" to="B17B18" fromLane="0" toLane="0" via=":B17_0_0" dir="s" state="M"/>
    <connection from="B16B17" to="B17B18" fromLane="1" toLane="1" via=":B17_0_1" dir="s" state="M"/>
    <connection from="B17B16" to="B16B15" fromLane="0" toLane="0" via=":B16_2_0" dir="s" state="M"/>
    <connection from="B17B16" to="B16B15" fromLane="1" toLane="1" via=":B16_2_1" dir="s" state="M"/>
    <connection from="B17B18" to="B18B19" fromLane="0" toLane="0" via=":B18_0_0" dir="s" state="M"/>
    <connection from="B17B18" to="B18B19" fromLane="1" toLane="1" via=":B18_0_1" dir="s" state="M"/>
    <connection from="B18B17" to="B17B16" fromLane="0" toLane="0" via=":B17_2_0" dir="s" state="M"/>
    <connection from="B18B17" to="B17B16" fromLane="1" toLane="1" via=":B17_2_1" dir="s" state="M"/>
    <connection from="B18B19" to="B19B20" fromLane="0" toLane="0" via=":B19_0_0" dir="s" state="M"/>
    <connection from="B18B19" to="B19B20" fromLane="1" toLane="1" via=":B19_0_1" dir="s" state="M"/>
    <connection from="B19B18" to="B18B17" fromLane="0" toLane="0" via=":B18_2_0" dir="s" state="M"/>
    <connection from="B19B18" to="B18B17" fromLane="1" toLane="1" via=":B18_2_1" dir="s" state="M"/>
    <connection from="B19B20" to="B20B21" fromLane="0" toLane="0" via=":B20_0_0" dir="s" state="M"/>
    <connection from="B19B20" to="B20B21" fromLane="1" toLane="1" via=":B20_0_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_1" dir="s" state="M"/>
    <connection from="B1B42" to="B42B41" fromLane="0" toLane="0" via=":B42_0_0" dir="s" state="M"/>
    <connection from="B1B42" to="B42B41" fromLane="1" toLane="1" via=":B42_0_1" dir="s" state="M"/>
    <connection from="B20B19" to="B19B18" fromLane="0" toLane="0" via=":B19_2_0" dir="s" state="M"/>
    <connection from="B20B19" to="B19B18" fromLane="1" toLane="1" via=":B19_2_1" dir="s" state="M"/>
    <connection from="B20B21" to="B21B22" fromLane="0" toLane="0" via=":B21_0_0" dir="s" state="M"/>
    <connection from="B20B21" to="B21B22" fromLane="1" toLane="1" via=":B21_0_1" dir="s" state="M"/>
    <connection from="B21B20" to="B20B19" fromLane="0" toLane="0" via=":B20_2_0" dir="s" state="M"/>
    <connection from="B21B20" to="B20B19" fromLane="1" toLane="1" via=":B20_2_1" dir="s" state="M"/>
    <connection from="B21B22" to="B22B23" fromLane="0" toLane="0" via=":B22_0_0" dir="s" state="M"/>
    <connection from="B21B22" to="B22B23" fromLane="1" toLane="1" via=":B22_0_1" dir="s" state="M"/>
    <connection from="B22B21" to="B21B20" fromLane="0" toLane="0" via=":B21_2_0" dir="s" state="M"/>
    <connection from="B22B21" to="B21B20" fromLane="1" toLane="1" via=":B21_2_1" dir="s" state="M"/>
    <connection from="B22B23" to="B23B24" fromLane="0" toLane="0" via=":B23_2_0" dir="s" state="M"/>
    <connection from="B22B23" to="B23B24" fromLane="1" toLane="1" via=":B23_2_1" dir="s" state="M"/>
    <connection from="B23B22" to="B22B21" fromLane="0" toLane="0" via=":B22_2_0" dir="s" state="M"/>
    <connection from="B23B22" to="B22B21" fromLane="1" toLane="1" via=":B22_2_1" dir="s" state="M"/>
    <connection from="B23B24" to="B24B25" fromLane="0" toLane="0" via=":B24_2_0" dir="s" state="M"/>
    <connection from="B23B24" to="B24B25" fromLane="1" toLane="1" via=":B24_2_1" dir="s" state="M"/>
    <connection from="B24B23" to="B23B22" fromLane="0" toLane="0" via=":B23_0_0" dir="s" state="M"/>
    <connection from="B24B23" to="B23B22" fromLane="1" toLane="1" via=":B23_0_1" dir="s" state="M"/>
    <connection from="B24B25" to="B25B26" fromLane="0" toLane="0" via=":B25_2_0" dir="s" state="M"/>
    <connection from="B24B25" to="B25B26" fromLane="1" toLane="1" via=":B25_2_1" dir="s" state="M"/>
    <connection from="B25B24" to="B24B23" fromLane="0" toLane="0" via=":B24_0_0" dir="s" state="M"/>
    <connection from="B25B24" to="B24B23" fromLane="1" toLane="1" via=":B24_0_1" dir="s" state="M"/>
    <connection from="B25B26" to="B26B27" fromLane="0" toLane="0" via=":B26_2_0" dir="s" state="M"/>
    <connection from="B25B26" to="B26B27" fromLane="1" toLane="1" via=":B26_2_1" dir="s" state="M"/>
    <connection from="B26B25" to="B25B24" fromLane="0" toLane="0" via=":B25_0_0" dir="s" state="M"/>
    <connection from="B26B25" to="B25B24" fromLane="1" toLane="1" via=":B25_0_1" dir="s" state="M"/>
    <connection from="B26B27" to="B27B28" fromLane="0" toLane="0" via=":B27_2_0" dir="s" state="M"/>
    <connection from="B26B27" to="B27B28" fromLane="1" toLane="1" via=":B27_2_1" dir="s" state="M"/>
    <connection from="B27B26" to="B26B25" fromLane="0" toLane="0" via=":B26_0_0" dir="s" state="M"/>
    <connection from="B27B26" to="B26B25" fromLane="1" toLane="1" via=":B26_0_1" dir="s" state="M"/>
    <connection from="B27B28" to="B28B29" fromLane="0" toLane="0" via=":B28_2_0" dir="s" state="M"/>
    <connection from="B27B28" to="B28B29" fromLane="1" toLane="1" via=":B28_2_1" dir="s" state="M"/>
    <connection from="B28B27" to="B27B26" fromLane="0" toLane="0" via=":B27_0_0" dir="s" state="M"/>
    <connection from="B28B27" to="B27B26" fromLane="1" toLane="1" via=":B27_0_1" dir="s" state="M"/>
    <connection from="B28B29" to="B29B30" fromLane="0" toLane="0" via=":B29_2_0" dir="s" state="M"/>
    <connection from="B28B29" to="B29B30" fromLane="1" toLane="1" via=":B29_2_1" dir="s" state="M"/>
    <connection from="B29B28" to="B28B27" fromLane="0" toLane="0" via=":B28_0_0" dir="s" state="M"/>
    <connection from="B29B28" to="B28B27" fromLane="1" toLane="1" via=":B28_0_1" dir="s" state="M"/>
    <connection from="B29B30" to="B30B31" fromLane="0" toLane="0" via=":B30_2_0" dir="s" state="M"/>
    <connection from="B29B30" to="B30B31" fromLane="1" toLane="1" via=":B30_2_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1B42" fromLane="0" toLane="0" via=":B1_2_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B42" fromLane="1" toLane="1" via=":B1_2_1" dir="s" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_0_1" dir="s" state="M"/>
    <connection from="B30B29" to="B29B28" fromLane="0" toLane="0" via=":B29_0_0" dir="s" state="M"/>
    <connection from="B30B29" to="B29B28" fromLane="1" toLane="1" via=":B29_0_1" dir="s" state="M"/>
    <connection from="B30B31" to="B31B32" fromLane="0" toLane="0" via=":B31_2_0" dir="s" state="M"/>
    <connection from="B30B31" to="B31B32" fromLane="1" toLane="1" via=":B31_2_1" dir="s" state="M"/>
    <connection from="B31B30" to="B30B29" fromLane="0" toLane="0" via=":B30_0_0" dir="s" state="M"/>
    <connection from="B31B30" to="B30B29" fromLane="1" toLane="1" via=":B30_0_1" dir="s" state="M"/>
    <connection from="B31B32" to="B32B33" fromLane="0" toLane="0" via=":B32_2_0" dir="s" state="M"/>
    <connection from="B31B32" to="B32B33" fromLane="1" toLane="1" via=":B32_2_1" dir="s" state="M"/>
    <connection from="B32B31" to="B31B30" fromLane="0" toLane="0" via=":B31_0_0" dir="s" state="M"/>
    <connection from="B32B31" to="B31B30" fromLane="1" toLane="1" via=":B31_0_1" dir="s" state="M"/>
    <connection from="B32B33" to="B33B34" fromLane="0" toLane="0" via=":B33_2_0" dir="s" state="M"/>
    <connection from="B32B33" to="B33B34" fromLane="1" toLane="1" via=":B33_2_1" dir="s" state="M"/>
    <connection from="B33B32" to="B32B31" fromLane="0" toLane="0" via=":B32_0_0" dir="s" state="M"/>
    <connection from="B33B32" to="B32B31" fromLane="1" toLane="1" via=":B32_0_1" dir="s" state="M"/>
    <connection from="B33B34" to="B34B35" fromLane="0" toLane="0" via=":B34_2_0" dir="s" state="M"/>
    <connection from="B33B34" to="B34B35" fromLane="1" toLane="1" via=":B34_2_1" dir="s" state="M"/>
    <connection from="B34B33" to="B33B32" fromLane="0" toLane="0" via=":B33_0_0" dir="s" state="M"/>
    <connection from="B34B33" to="B33B32" fromLane="1" toLane="1" via=":B33_0_1" dir="s" state="M"/>
    <connection from="B34B35" to="B35B36" fromLane="0" toLane="0" via=":B35_2_0" dir="s" state="M"/>
    <connection from="B34B35" to="B35B36" fromLane="1" toLane="1" via=":B35_2_1" dir="s" state="M"/>
    <connection from="B35B34" to="B34B33" fromLane="0" toLane="0" via=":B34_0_0" dir="s" state="M"/>
    <connection from="B35B34" to="B34B33" fromLane="1" toLane="1" via=":B34_0_1" dir="s" state="M"/>
    <connection from="B35B36" to="B36B37" fromLane="0" toLane="0" via=":B36_2_0" dir="s" state="M"/>
    <connection from="B35B36" to="B36B37" fromLane="1" toLane="1" via=":B36_2_1" dir="s" state="M"/>
    <connection from="B36B35" to="B35B34" fromLane="0" toLane="0" via=":B35_0_0" dir="s" state="M"/>
    <connection from="B36B35" to="B35B34" fromLane="1" toLane="1" via=":B35_0_1" dir="s" state="M"/>
    <connection from="B36B37" to="B37B38" fromLane="0" toLane="0" via=":B37_2_0" dir="s" state="M"/>
    <connection from="B36B37" to="B37B38" fromLane="1" toLane="1" via=":B37_2_1" dir="s" state="M"/>
    <connection from="B37B36" to="B36B35" fromLane="0" toLane="0" via=":B36_0_0" dir="s" state="M"/>
    <connection from="B37B36" to="B36B35" fromLane="1" toLane="1" via=":B36_0_1" dir="s" state="M"/>
    <connection from="B37B38" to="B38B39" fromLane="0" toLane="0" via=":B38_2_0" dir="s" state="M"/>
    <connection from="B37B38" to="B38B39" fromLane="1" toLane="1" via=":B38_2_1" dir="s" state="M"/>
    <connection from="B38B37" to="B37B36" fromLane="0" toLane="0" via=":B37_0_0" dir="s" state="M"/>
    <connection from="B38B37" to="B37B36" fromLane="1" toLane="1" via=":B37_0_1" dir="s" state="M"/>
    <connection from="B38B39" to="B39B40" fromLane="0" toLane="0" via=":B39_2_0" dir="s" state="M"/>
    <connection from="B38B39" to="B39B40" fromLane="1" toLane="1" via=":B39_2_1" dir="s" state="M"/>
    <connection from="B39B38" to="B38B37" fromLane="0" toLane="0" via=":B38_0_0" dir="s" state="M"/>
    <connection from="B39B38" to="B38B37" fromLane="1" toLane="1" via=":B38_0_1" dir="s" state="M"/>
    <connection from="B39B40" to="B40B41" fromLane="0" toLane="0" via=":B40_2_0" dir="s" state="M"/>
    <connection from="B39B40" to="B40B41" fromLane="1" toLane="1" via=":B40_2_1" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_1" dir="s" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_0_0" dir="s" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_0_1" dir="s" state="M"/>
    <connection from="B40B39" to="B39B38" fromLane="0" toLane="0" via=":B39_0_0" dir="s" state="M"/>
    <connection from="B40B39" to="B39B38" fromLane="1" toLane="1" via=":B39_0_1" dir="s" state="M"/>
    <connection from="B40B41" to="B41B42" fromLane="0" toLane="0" via=":B41_2_0" dir="s" state="M"/>
    <connection from="B40B41" to="B41B42" fromLane="1" toLane="1" via=":B41_2_1" dir="s" state="M"/>
    <connection from="B41B40" to="B40B39" fromLane="0" toLane="0" via=":B40_0_0" dir="s" state="M"/>
    <connection from="B41B40" to="B40B39" fromLane="1" toLane="1" via=":B40_0_1" dir="s" state="M"/>
    <connection from="B41B42" to="B42B1" fromLane="0" toLane="0" via=":B42_2_0" dir="s" state="M"/>
    <connection from="B41B42" to="B42B1" fromLane="1" toLane="1" via=":B42_2_1" dir="s" state="M"/>
    <connection from="B42B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="s" state="M"/>
    <connection from="B42B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" dir="s" state="M"/>
    <connection from="B42B41" to="B41B40" fromLane="0" toLane="0" via=":B41_0_0" dir="s" state="M"/>
    <connection from="B42B41" to="B41B40" fromLane="1" toLane="1" via=":B41_0_1" dir="s" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="s" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_2_1" dir="s" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_0_0" dir="s" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_0_1" dir="s" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_2_0" dir="s" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_2_1" dir="s" state="M"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_0_0" dir="s" state="M"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_0_1" dir="s" state="M"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_2_0" dir="s" state="M"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_2_1" dir="s" state="M"/>
    <connection from="B6B7" to="B7B8" fromLane="0" toLane="0" via=":B7_0_0" dir="s" state="M"/>
    <connection from="B6B7" to="B7B8" fromLane="1" toLane="1" via=":B7_0_1" dir="s" state="M"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_2_0" dir="s" state="M"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="1" via=":B6_2_1" dir="s" state="M"/>
    <connection from="B7B8" to="B8B9" fromLane="0" toLane="0" via=":B8_0_0" dir="s" state="M"/>
    <connection from="B7B8" to="B8B9" fromLane="1" toLane="1" via=":B8_0_1" dir="s" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_2_0" dir="s" state="M"/>
    <connection from="B8B7" to="B7B6" fromLane="1" toLane="1" via=":B7_2_1" dir="s" state="M"/>
    <connection from="B8B9" to="B9B10" fromLane="0" toLane="0" via=":B9_0_0" dir="s" state="M"/>
    <connection from="B8B9" to="B9B10" fromLane="1" toLane="1" via=":B9_0_1" dir="s" state="M"/>
    <connection from="B9B10" to="B10B11" fromLane="0" toLane="0" via=":B10_0_0" dir="s" state="M"/>
    <connection from="B9B10" to="B10B11" fromLane="1" toLane="1" via=":B10_0_1" dir="s" state="M"/>
    <connection from="B9B8" to="B8B7" fromLane="0" toLane="0" via=":B8_2_0" dir="s" state="M"/>
    <connection from="B9B8" to="B8B7" fromLane="1" toLane="1" via=":B8_2_1" dir="s" state="M"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B10_0" to="B10B11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B10_0" to="B10B11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B10_2" to="B10B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B10_2" to="B10B9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B11_0" to="B11B12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B11_0" to="B11B12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B11_2" to="B11B10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B11_2" to="B11B10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B12_0" to="B12B13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B12_0" to="B12B13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B12_2" to="B12B11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B12_2" to="B12B11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B13_0" to="B13B14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B13_0" to="B13B14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B13_2" to="B13B12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B13_2" to="B13B12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B14_0" to="B14B15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B14_0" to="B14B15" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B14_2" to="B14B13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B14_2" to="B14B13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B15_0" to="B15B16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B15_0" to="B15B16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B15_2" to="B15B14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B15_2" to="B15B14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B16_0" to="B16B17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B16_0" to="B16B17" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B16_2" to="B16B15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B16_2" to="B16B15" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B17_0" to="B17B18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B17_0" to="B17B18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B17_2" to="B17B16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B17_2" to="B17B16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B18_0" to="B18B19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B18_0" to="B18B19" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B18_2" to="B18B17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B18_2" to="B18B17" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B19_0" to="B19B20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B19_0" to="B19B20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B19_2" to="B19B18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B19_2" to="B19B18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B20_0" to="B20B21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B20_0" to="B20B21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B20_2" to="B20B19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B20_2" to="B20B19" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B21_0" to="B21B22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B21_0" to="B21B22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B21_2" to="B21B20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B21_2" to="B21B20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B22_0" to="B22B23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B22_0" to="B22B23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B22_2" to="B22B21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B22_2" to="B22B21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B23_0" to="B23B22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B23_0" to="B23B22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B23_2" to="B23B24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B23_2" to="B23B24" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B24_0" to="B24B23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B24_0" to="B24B23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B24_2" to="B24B25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B24_2" to="B24B25" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B25_0" to="B25B24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B25_0" to="B25B24" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B25_2" to="B25B26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B25_2" to="B25B26" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B26_0" to="B26B25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B26_0" to="B26B25" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B26_2" to="B26B27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B26_2" to="B26B27" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B27_0" to="B27B26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B27_0" to="B27B26" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B27_2" to="B27B28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B27_2" to="B27B28" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B28_0" to="B28B27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B28_0" to="B28B27" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B28_2" to="B28B29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B28_2" to="B28B29" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B29_0" to="B29B28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B29_0" to="B29B28" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B29_2" to="B29B30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B29_2" to="B29B30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B30_0" to="B30B29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B30_0" to="B30B29" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B30_2" to="B30B31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B30_2" to="B30B31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B31_0" to="B31B30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B31_0" to="B31B30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B31_2" to="B31B32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B31_2" to="B31B32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B32_0" to="B32B31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B32_0" to="B32B31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B32_2" to="B32B33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B32_2" to="B32B33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B33_0" to="B33B32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B33_0" to="B33B32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B33_2" to="B33B34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B33_2" to="B33B34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B34_0" to="B34B33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B34_0" to="B34B33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B34_2" to="B34B35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B34_2" to="B34B35" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B35_0" to="B35B34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B35_0" to="B35B34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B35_2" to="B35B36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B35_2" to="B35B36" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B36_0" to="B36B35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B36_0" to="B36B35" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B36_2" to="B36B37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B36_2" to="B36B37" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B37_0" to="B37B36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B37_0" to="B37B36" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B37_2" to="B37B38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B37_2" to="B37B38" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B38_0" to="B38B37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B38_0" to="B38B37" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B38_2" to="B38B39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B38_2" to="B38B39" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B39_0" to="B39B38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B39_0" to="B39B38" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B39_2" to="B39B40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B39_2" to="B39B40" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B40_0" to="B40B39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B40_0" to="B40B39" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B40_2" to="B40B41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B40_2" to="B40B41" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B41_0" to="B41B40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B41_0" to="B41B40" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B41_2" to="B41B42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B41_2" to="B41B42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B42_0" to="B42B41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B42_0" to="B42B41" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B42_2" to="B42B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B42_2" to="B42B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_0" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_0" to="B5B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_2" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_2" to="B5B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_0" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_0" to="B6B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_2" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_2" to="B6B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_0" to="B7B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_0" to="B7B8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_2" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_2" to="B7B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_0" to="B8B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_0" to="B8B9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B8_2" to="B8B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_2" to="B8B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B9_0" to="B9B10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_0" to="B9B10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B9_2" to="B9B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_2" to="B9B8" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
