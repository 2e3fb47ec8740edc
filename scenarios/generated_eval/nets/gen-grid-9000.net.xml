<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,276.00,414.00" origBoundary="0.00,0.00,276.00,414.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="10.95" length="27.50" width="3.10" shape="-7.75,9.30 -6.68,1.84 -3.49,-3.49 1.84,-6.68 9.30,-7.75"/>
        <lane id=":A0_0_1" index="1" speed="9.94" length="22.50" width="3.10" shape="-4.65,9.30 -3.78,3.20 -1.16,-1.16 3.20,-3.78 9.30,-4.65"/>
        <lane id=":A0_0_2" index="2" speed="8.82" length="17.50" width="3.10" shape="-1.55,9.30 -0.87,4.55 1.16,1.16 4.55,-0.87 9.30,-1.55"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="3.84" length="2.50" width="3.10" shape="9.30,7.75 8.62,7.85 8.14,8.14 7.85,8.62 7.75,9.30"/>
        <lane id=":A0_3_1" index="1" speed="5.98" length="7.50" width="3.10" shape="9.30,4.65 7.27,4.94 5.81,5.81 4.94,7.27 4.65,9.30"/>
        <lane id=":A0_3_2" index="2" speed="7.54" length="12.50" width="3.10" shape="9.30,1.55 5.91,2.03 3.49,3.49 2.03,5.91 1.55,9.30"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="12.00" length="26.60" width="3.10" shape="-7.75,151.30 -7.75,124.70"/>
        <lane id=":A1_0_1" index="1" speed="12.00" length="26.60" width="3.10" shape="-4.65,151.30 -4.65,124.70"/>
        <lane id=":A1_0_2" index="2" speed="12.00" length="26.60" width="3.10" shape="-1.55,151.30 -1.55,124.70"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="10.75" length="5.59" width="3.10" shape="-1.55,151.30 -0.89,145.75"/>
        <lane id=":A1_3_1" index="1" speed="10.24" length="4.66" width="3.10" shape="-1.55,151.30 -0.89,146.69"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="10.75" length="20.90" width="3.10" shape="-0.89,145.75 -0.62,143.45 2.16,137.84 6.80,134.47 13.30,133.35"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="10.24" length="19.29" width="3.10" shape="-0.89,146.69 -0.62,144.80 2.16,140.16 6.80,137.38 13.30,136.45"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="13.30,145.75 10.87,146.10 9.14,147.14 8.10,148.87 7.75,151.30"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="11.22" length="28.95" width="3.10" shape="13.30,142.65 5.45,141.53 -0.16,138.16 -3.53,132.55 -4.65,124.70"/>
        <lane id=":A1_6_1" index="1" speed="10.24" length="23.95" width="3.10" shape="13.30,139.55 6.80,138.62 2.16,135.84 -0.62,131.20 -1.55,124.70"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.47" length="8.95" width="3.10" shape="7.75,124.70 8.10,127.13 9.14,128.86 10.87,129.90 13.30,130.25"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="12.00" length="26.60" width="3.10" shape="7.75,124.70 7.75,151.30"/>
        <lane id=":A1_9_1" index="1" speed="12.00" length="26.60" width="3.10" shape="4.65,124.70 4.65,151.30"/>
        <lane id=":A1_9_2" index="2" speed="12.00" length="26.60" width="3.10" shape="1.55,124.70 1.55,151.30"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="12.00" length="26.60" width="3.10" shape="-7.75,289.30 -7.75,262.70"/>
        <lane id=":A2_0_1" index="1" speed="12.00" length="26.60" width="3.10" shape="-4.65,289.30 -4.65,262.70"/>
        <lane id=":A2_0_2" index="2" speed="12.00" length="26.60" width="3.10" shape="-1.55,289.30 -1.55,262.70"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="10.75" length="5.59" width="3.10" shape="-1.55,289.30 -0.89,283.75"/>
        <lane id=":A2_3_1" index="1" speed="10.24" length="4.66" width="3.10" shape="-1.55,289.30 -0.89,284.69"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="10.75" length="20.90" width="3.10" shape="-0.89,283.75 -0.62,281.45 2.16,275.84 6.80,272.47 13.30,271.35"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="10.24" length="19.29" width="3.10" shape="-0.89,284.69 -0.62,282.80 2.16,278.16 6.80,275.38 13.30,274.45"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="13.30,283.75 10.87,284.10 9.14,285.14 8.10,286.87 7.75,289.30"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="11.22" length="28.95" width="3.10" shape="13.30,280.65 5.45,279.53 -0.16,276.16 -3.53,270.55 -4.65,262.70"/>
        <lane id=":A2_6_1" index="1" speed="10.24" length="23.95" width="3.10" shape="13.30,277.55 6.80,276.62 2.16,273.84 -0.62,269.20 -1.55,262.70"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.47" length="8.95" width="3.10" shape="7.75,262.70 8.10,265.13 9.14,266.86 10.87,267.90 13.30,268.25"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="12.00" length="26.60" width="3.10" shape="7.75,262.70 7.75,289.30"/>
        <lane id=":A2_9_1" index="1" speed="12.00" length="26.60" width="3.10" shape="4.65,262.70 4.65,289.30"/>
        <lane id=":A2_9_2" index="2" speed="12.00" length="26.60" width="3.10" shape="1.55,262.70 1.55,289.30"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="10.95" length="27.50" width="3.10" shape="9.30,421.75 1.84,420.68 -3.49,417.49 -6.68,412.16 -7.75,404.70"/>
        <lane id=":A3_0_1" index="1" speed="9.94" length="22.50" width="3.10" shape="9.30,418.65 3.20,417.78 -1.16,415.16 -3.78,410.80 -4.65,404.70"/>
        <lane id=":A3_0_2" index="2" speed="8.82" length="17.50" width="3.10" shape="9.30,415.55 4.55,414.87 1.16,412.84 -0.87,409.45 -1.55,404.70"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="3.84" length="2.50" width="3.10" shape="7.75,404.70 7.85,405.38 8.14,405.86 8.62,406.15 9.30,406.25"/>
        <lane id=":A3_3_1" index="1" speed="5.98" length="7.50" width="3.10" shape="4.65,404.70 4.94,406.73 5.81,408.19 7.27,409.06 9.30,409.35"/>
        <lane id=":A3_3_2" index="2" speed="7.54" length="12.50" width="3.10" shape="1.55,404.70 2.03,408.09 3.49,410.51 5.91,411.97 9.30,412.45"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="130.25,13.30 129.90,10.87 128.86,9.14 127.13,8.10 124.70,7.75"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="11.22" length="28.95" width="3.10" shape="133.35,13.30 134.47,5.45 137.84,-0.16 143.45,-3.53 151.30,-4.65"/>
        <lane id=":B0_1_1" index="1" speed="10.24" length="23.95" width="3.10" shape="136.45,13.30 137.38,6.80 140.16,2.16 144.80,-0.62 151.30,-1.55"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.47" length="8.95" width="3.10" shape="151.30,7.75 148.87,8.10 147.14,9.14 146.10,10.87 145.75,13.30"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="12.00" length="26.60" width="3.10" shape="151.30,7.75 124.70,7.75"/>
        <lane id=":B0_4_1" index="1" speed="12.00" length="26.60" width="3.10" shape="151.30,4.65 124.70,4.65"/>
        <lane id=":B0_4_2" index="2" speed="12.00" length="26.60" width="3.10" shape="151.30,1.55 124.70,1.55"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="12.00" length="26.60" width="3.10" shape="124.70,-7.75 151.30,-7.75"/>
        <lane id=":B0_7_1" index="1" speed="12.00" length="26.60" width="3.10" shape="124.70,-4.65 151.30,-4.65"/>
        <lane id=":B0_7_2" index="2" speed="12.00" length="26.60" width="3.10" shape="124.70,-1.55 151.30,-1.55"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="10.75" length="5.59" width="3.10" shape="124.70,-1.55 130.25,-0.89"/>
        <lane id=":B0_10_1" index="1" speed="10.24" length="4.66" width="3.10" shape="124.70,-1.55 129.31,-0.89"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="10.75" length="20.90" width="3.10" shape="130.25,-0.89 132.55,-0.62 138.16,2.16 141.53,6.80 142.65,13.30"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="10.24" length="19.29" width="3.10" shape="129.31,-0.89 131.20,-0.62 135.84,2.16 138.62,6.80 139.55,13.30"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="130.25,151.30 129.90,148.87 128.86,147.14 127.13,146.10 124.70,145.75"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="12.00" length="26.60" width="3.10" shape="130.25,151.30 130.25,124.70"/>
        <lane id=":B1_1_1" index="1" speed="12.00" length="26.60" width="3.10" shape="133.35,151.30 133.35,124.70"/>
        <lane id=":B1_1_2" index="2" speed="12.00" length="26.60" width="3.10" shape="136.45,151.30 136.45,124.70"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="10.24" length="4.66" width="3.10" shape="136.45,151.30 137.11,146.69"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="10.24" length="19.29" width="3.10" shape="137.11,146.69 137.38,144.80 140.16,140.16 144.80,137.38 151.30,136.45"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="151.30,145.75 148.87,146.10 147.14,147.14 146.10,148.87 145.75,151.30"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="12.00" length="26.60" width="3.10" shape="151.30,145.75 124.70,145.75"/>
        <lane id=":B1_6_1" index="1" speed="12.00" length="26.60" width="3.10" shape="151.30,142.65 124.70,142.65"/>
        <lane id=":B1_6_2" index="2" speed="12.00" length="26.60" width="3.10" shape="151.30,139.55 124.70,139.55"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="10.24" length="23.95" width="3.10" shape="151.30,139.55 144.80,138.62 140.16,135.84 137.38,131.20 136.45,124.70"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.47" length="8.95" width="3.10" shape="145.75,124.70 146.10,127.13 147.14,128.86 148.87,129.90 151.30,130.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="12.00" length="26.60" width="3.10" shape="145.75,124.70 145.75,151.30"/>
        <lane id=":B1_11_1" index="1" speed="12.00" length="26.60" width="3.10" shape="142.65,124.70 142.65,151.30"/>
        <lane id=":B1_11_2" index="2" speed="12.00" length="26.60" width="3.10" shape="139.55,124.70 139.55,151.30"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="10.24" length="4.66" width="3.10" shape="139.55,124.70 138.89,129.31"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="10.24" length="19.29" width="3.10" shape="138.89,129.31 138.62,131.20 135.84,135.84 131.20,138.62 124.70,139.55"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="6.47" length="8.95" width="3.10" shape="124.70,130.25 127.13,129.90 128.86,128.86 129.90,127.13 130.25,124.70"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="12.00" length="26.60" width="3.10" shape="124.70,130.25 151.30,130.25"/>
        <lane id=":B1_16_1" index="1" speed="12.00" length="26.60" width="3.10" shape="124.70,133.35 151.30,133.35"/>
        <lane id=":B1_16_2" index="2" speed="12.00" length="26.60" width="3.10" shape="124.70,136.45 151.30,136.45"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="10.24" length="23.95" width="3.10" shape="124.70,136.45 131.20,137.38 135.84,140.16 138.62,144.80 139.55,151.30"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="130.25,289.30 129.90,286.87 128.86,285.14 127.13,284.10 124.70,283.75"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="12.00" length="26.60" width="3.10" shape="130.25,289.30 130.25,262.70"/>
        <lane id=":B2_1_1" index="1" speed="12.00" length="26.60" width="3.10" shape="133.35,289.30 133.35,262.70"/>
        <lane id=":B2_1_2" index="2" speed="12.00" length="26.60" width="3.10" shape="136.45,289.30 136.45,262.70"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="10.24" length="4.66" width="3.10" shape="136.45,289.30 137.11,284.69"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="10.24" length="19.29" width="3.10" shape="137.11,284.69 137.38,282.80 140.16,278.16 144.80,275.38 151.30,274.45"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="151.30,283.75 148.87,284.10 147.14,285.14 146.10,286.87 145.75,289.30"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="12.00" length="26.60" width="3.10" shape="151.30,283.75 124.70,283.75"/>
        <lane id=":B2_6_1" index="1" speed="12.00" length="26.60" width="3.10" shape="151.30,280.65 124.70,280.65"/>
        <lane id=":B2_6_2" index="2" speed="12.00" length="26.60" width="3.10" shape="151.30,277.55 124.70,277.55"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="10.24" length="23.95" width="3.10" shape="151.30,277.55 144.80,276.62 140.16,273.84 137.38,269.20 136.45,262.70"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.47" length="8.95" width="3.10" shape="145.75,262.70 146.10,265.13 147.14,266.86 148.87,267.90 151.30,268.25"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="12.00" length="26.60" width="3.10" shape="145.75,262.70 145.75,289.30"/>
        <lane id=":B2_11_1" index="1" speed="12.00" length="26.60" width="3.10" shape="142.65,262.70 142.65,289.30"/>
        <lane id=":B2_11_2" index="2" speed="12.00" length="26.60" width="3.10" shape="139.55,262.70 139.55,289.30"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="10.24" length="4.66" width="3.10" shape="139.55,262.70 138.89,267.31"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="10.24" length="19.29" width="3.10" shape="138.89,267.31 138.62,269.20 135.84,273.84 131.20,276.62 124.70,277.55"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="6.47" length="8.95" width="3.10" shape="124.70,268.25 127.13,267.90 128.86,266.86 129.90,265.13 130.25,262.70"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="12.00" length="26.60" width="3.10" shape="124.70,268.25 151.30,268.25"/>
        <lane id=":B2_16_1" index="1" speed="12.00" length="26.60" width="3.10" shape="124.70,271.35 151.30,271.35"/>
        <lane id=":B2_16_2" index="2" speed="12.00" length="26.60" width="3.10" shape="124.70,274.45 151.30,274.45"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="10.24" length="23.95" width="3.10" shape="124.70,274.45 131.20,275.38 135.84,278.16 138.62,282.80 139.55,289.30"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="12.00" length="26.60" width="3.10" shape="151.30,421.75 124.70,421.75"/>
        <lane id=":B3_0_1" index="1" speed="12.00" length="26.60" width="3.10" shape="151.30,418.65 124.70,418.65"/>
        <lane id=":B3_0_2" index="2" speed="12.00" length="26.60" width="3.10" shape="151.30,415.55 124.70,415.55"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="10.75" length="5.59" width="3.10" shape="151.30,415.55 145.75,414.89"/>
        <lane id=":B3_3_1" index="1" speed="10.24" length="4.66" width="3.10" shape="151.30,415.55 146.69,414.89"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="10.75" length="20.90" width="3.10" shape="145.75,414.89 143.45,414.62 137.84,411.84 134.47,407.20 133.35,400.70"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="10.24" length="19.29" width="3.10" shape="146.69,414.89 144.80,414.62 140.16,411.84 137.38,407.20 136.45,400.70"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="145.75,400.70 146.10,403.13 147.14,404.86 148.87,405.90 151.30,406.25"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="11.22" length="28.95" width="3.10" shape="142.65,400.70 141.53,408.55 138.16,414.16 132.55,417.53 124.70,418.65"/>
        <lane id=":B3_6_1" index="1" speed="10.24" length="23.95" width="3.10" shape="139.55,400.70 138.62,407.20 135.84,411.84 131.20,414.62 124.70,415.55"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.47" length="8.95" width="3.10" shape="124.70,406.25 127.13,405.90 128.86,404.86 129.90,403.13 130.25,400.70"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="12.00" length="26.60" width="3.10" shape="124.70,406.25 151.30,406.25"/>
        <lane id=":B3_9_1" index="1" speed="12.00" length="26.60" width="3.10" shape="124.70,409.35 151.30,409.35"/>
        <lane id=":B3_9_2" index="2" speed="12.00" length="26.60" width="3.10" shape="124.70,412.45 151.30,412.45"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="3.84" length="2.50" width="3.10" shape="268.25,9.30 268.15,8.62 267.86,8.14 267.38,7.85 266.70,7.75"/>
        <lane id=":C0_0_1" index="1" speed="5.98" length="7.50" width="3.10" shape="271.35,9.30 271.06,7.27 270.19,5.81 268.73,4.94 266.70,4.65"/>
        <lane id=":C0_0_2" index="2" speed="7.54" length="12.50" width="3.10" shape="274.45,9.30 273.97,5.91 272.51,3.49 270.09,2.03 266.70,1.55"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="10.95" length="27.50" width="3.10" shape="266.70,-7.75 274.16,-6.68 279.49,-3.49 282.68,1.84 283.75,9.30"/>
        <lane id=":C0_3_1" index="1" speed="9.94" length="22.50" width="3.10" shape="266.70,-4.65 272.80,-3.78 277.16,-1.16 279.78,3.20 280.65,9.30"/>
        <lane id=":C0_3_2" index="2" speed="8.82" length="17.50" width="3.10" shape="266.70,-1.55 271.45,-0.87 274.84,1.16 276.87,4.55 277.55,9.30"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="268.25,151.30 267.90,148.87 266.86,147.14 265.13,146.10 262.70,145.75"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="12.00" length="26.60" width="3.10" shape="268.25,151.30 268.25,124.70"/>
        <lane id=":C1_1_1" index="1" speed="12.00" length="26.60" width="3.10" shape="271.35,151.30 271.35,124.70"/>
        <lane id=":C1_1_2" index="2" speed="12.00" length="26.60" width="3.10" shape="274.45,151.30 274.45,124.70"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="12.00" length="26.60" width="3.10" shape="283.75,124.70 283.75,151.30"/>
        <lane id=":C1_4_1" index="1" speed="12.00" length="26.60" width="3.10" shape="280.65,124.70 280.65,151.30"/>
        <lane id=":C1_4_2" index="2" speed="12.00" length="26.60" width="3.10" shape="277.55,124.70 277.55,151.30"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="10.75" length="5.59" width="3.10" shape="277.55,124.70 276.89,130.25"/>
        <lane id=":C1_7_1" index="1" speed="10.24" length="4.66" width="3.10" shape="277.55,124.70 276.89,129.31"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="10.75" length="20.90" width="3.10" shape="276.89,130.25 276.62,132.55 273.84,138.16 269.20,141.53 262.70,142.65"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="10.24" length="19.29" width="3.10" shape="276.89,129.31 276.62,131.20 273.84,135.84 269.20,138.62 262.70,139.55"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.47" length="8.95" width="3.10" shape="262.70,130.25 265.13,129.90 266.86,128.86 267.90,127.13 268.25,124.70"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="11.22" length="28.95" width="3.10" shape="262.70,133.35 270.55,134.47 276.16,137.84 279.53,143.45 280.65,151.30"/>
        <lane id=":C1_10_1" index="1" speed="10.24" length="23.95" width="3.10" shape="262.70,136.45 269.20,137.38 273.84,140.16 276.62,144.80 277.55,151.30"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="268.25,289.30 267.90,286.87 266.86,285.14 265.13,284.10 262.70,283.75"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="12.00" length="26.60" width="3.10" shape="268.25,289.30 268.25,262.70"/>
        <lane id=":C2_1_1" index="1" speed="12.00" length="26.60" width="3.10" shape="271.35,289.30 271.35,262.70"/>
        <lane id=":C2_1_2" index="2" speed="12.00" length="26.60" width="3.10" shape="274.45,289.30 274.45,262.70"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="12.00" length="26.60" width="3.10" shape="283.75,262.70 283.75,289.30"/>
        <lane id=":C2_4_1" index="1" speed="12.00" length="26.60" width="3.10" shape="280.65,262.70 280.65,289.30"/>
        <lane id=":C2_4_2" index="2" speed="12.00" length="26.60" width="3.10" shape="277.55,262.70 277.55,289.30"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="10.75" length="5.59" width="3.10" shape="277.55,262.70 276.89,268.25"/>
        <lane id=":C2_7_1" index="1" speed="10.24" length="4.66" width="3.10" shape="277.55,262.70 276.89,267.31"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="10.75" length="20.90" width="3.10" shape="276.89,268.25 276.62,270.55 273.84,276.16 269.20,279.53 262.70,280.65"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="10.24" length="19.29" width="3.10" shape="276.89,267.31 276.62,269.20 273.84,273.84 269.20,276.62 262.70,277.55"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.47" length="8.95" width="3.10" shape="262.70,268.25 265.13,267.90 266.86,266.86 267.90,265.13 268.25,262.70"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="11.22" length="28.95" width="3.10" shape="262.70,271.35 270.55,272.47 276.16,275.84 279.53,281.45 280.65,289.30"/>
        <lane id=":C2_10_1" index="1" speed="10.24" length="23.95" width="3.10" shape="262.70,274.45 269.20,275.38 273.84,278.16 276.62,282.80 277.55,289.30"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="10.95" length="27.50" width="3.10" shape="283.75,404.70 282.68,412.16 279.49,417.49 274.16,420.68 266.70,421.75"/>
        <lane id=":C3_0_1" index="1" speed="9.94" length="22.50" width="3.10" shape="280.65,404.70 279.78,410.80 277.16,415.16 272.80,417.78 266.70,418.65"/>
        <lane id=":C3_0_2" index="2" speed="8.82" length="17.50" width="3.10" shape="277.55,404.70 276.87,409.45 274.84,412.84 271.45,414.87 266.70,415.55"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="3.84" length="2.50" width="3.10" shape="266.70,406.25 267.38,406.15 267.86,405.86 268.15,405.38 268.25,404.70"/>
        <lane id=":C3_3_1" index="1" speed="5.98" length="7.50" width="3.10" shape="266.70,409.35 268.73,409.06 270.19,408.19 271.06,406.73 271.35,404.70"/>
        <lane id=":C3_3_2" index="2" speed="7.54" length="12.50" width="3.10" shape="266.70,412.45 270.09,411.97 272.51,410.51 273.97,408.09 274.45,404.70"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="12.00" length="115.40" width="3.10" shape="7.75,9.30 7.75,124.70"/>
        <lane id="A0A1_1" index="1" speed="12.00" length="115.40" width="3.10" shape="4.65,9.30 4.65,124.70"/>
        <lane id="A0A1_2" index="2" speed="12.00" length="115.40" width="3.10" shape="1.55,9.30 1.55,124.70"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="12.00" length="115.40" width="3.10" shape="9.30,-7.75 124.70,-7.75"/>
        <lane id="A0B0_1" index="1" speed="12.00" length="115.40" width="3.10" shape="9.30,-4.65 124.70,-4.65"/>
        <lane id="A0B0_2" index="2" speed="12.00" length="115.40" width="3.10" shape="9.30,-1.55 124.70,-1.55"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="12.00" length="115.40" width="3.10" shape="-7.75,124.70 -7.75,9.30"/>
        <lane id="A1A0_1" index="1" speed="12.00" length="115.40" width="3.10" shape="-4.65,124.70 -4.65,9.30"/>
        <lane id="A1A0_2" index="2" speed="12.00" length="115.40" width="3.10" shape="-1.55,124.70 -1.55,9.30"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="7.75,151.30 7.75,262.70"/>
        <lane id="A1A2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="4.65,151.30 4.65,262.70"/>
        <lane id="A1A2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="1.55,151.30 1.55,262.70"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="13.30,130.25 124.70,130.25"/>
        <lane id="A1B1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="13.30,133.35 124.70,133.35"/>
        <lane id="A1B1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="13.30,136.45 124.70,136.45"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="-7.75,262.70 -7.75,151.30"/>
        <lane id="A2A1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="-4.65,262.70 -4.65,151.30"/>
        <lane id="A2A1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="-1.55,262.70 -1.55,151.30"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="12.00" length="115.40" width="3.10" shape="7.75,289.30 7.75,404.70"/>
        <lane id="A2A3_1" index="1" speed="12.00" length="115.40" width="3.10" shape="4.65,289.30 4.65,404.70"/>
        <lane id="A2A3_2" index="2" speed="12.00" length="115.40" width="3.10" shape="1.55,289.30 1.55,404.70"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="13.30,268.25 124.70,268.25"/>
        <lane id="A2B2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="13.30,271.35 124.70,271.35"/>
        <lane id="A2B2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="13.30,274.45 124.70,274.45"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="12.00" length="115.40" width="3.10" shape="-7.75,404.70 -7.75,289.30"/>
        <lane id="A3A2_1" index="1" speed="12.00" length="115.40" width="3.10" shape="-4.65,404.70 -4.65,289.30"/>
        <lane id="A3A2_2" index="2" speed="12.00" length="115.40" width="3.10" shape="-1.55,404.70 -1.55,289.30"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="12.00" length="115.40" width="3.10" shape="9.30,406.25 124.70,406.25"/>
        <lane id="A3B3_1" index="1" speed="12.00" length="115.40" width="3.10" shape="9.30,409.35 124.70,409.35"/>
        <lane id="A3B3_2" index="2" speed="12.00" length="115.40" width="3.10" shape="9.30,412.45 124.70,412.45"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="12.00" length="115.40" width="3.10" shape="124.70,7.75 9.30,7.75"/>
        <lane id="B0A0_1" index="1" speed="12.00" length="115.40" width="3.10" shape="124.70,4.65 9.30,4.65"/>
        <lane id="B0A0_2" index="2" speed="12.00" length="115.40" width="3.10" shape="124.70,1.55 9.30,1.55"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="145.75,13.30 145.75,124.70"/>
        <lane id="B0B1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="142.65,13.30 142.65,124.70"/>
        <lane id="B0B1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="139.55,13.30 139.55,124.70"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="12.00" length="115.40" width="3.10" shape="151.30,-7.75 266.70,-7.75"/>
        <lane id="B0C0_1" index="1" speed="12.00" length="115.40" width="3.10" shape="151.30,-4.65 266.70,-4.65"/>
        <lane id="B0C0_2" index="2" speed="12.00" length="115.40" width="3.10" shape="151.30,-1.55 266.70,-1.55"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="124.70,145.75 13.30,145.75"/>
        <lane id="B1A1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="124.70,142.65 13.30,142.65"/>
        <lane id="B1A1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="124.70,139.55 13.30,139.55"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="12.00" length="111.40" width="3.10" shape="130.25,124.70 130.25,13.30"/>
        <lane id="B1B0_1" index="1" speed="12.00" length="111.40" width="3.10" shape="133.35,124.70 133.35,13.30"/>
        <lane id="B1B0_2" index="2" speed="12.00" length="111.40" width="3.10" shape="136.45,124.70 136.45,13.30"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="145.75,151.30 145.75,262.70"/>
        <lane id="B1B2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="142.65,151.30 142.65,262.70"/>
        <lane id="B1B2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="139.55,151.30 139.55,262.70"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="151.30,130.25 262.70,130.25"/>
        <lane id="B1C1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="151.30,133.35 262.70,133.35"/>
        <lane id="B1C1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="151.30,136.45 262.70,136.45"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="124.70,283.75 13.30,283.75"/>
        <lane id="B2A2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="124.70,280.65 13.30,280.65"/>
        <lane id="B2A2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="124.70,277.55 13.30,277.55"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="130.25,262.70 130.25,151.30"/>
        <lane id="B2B1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="133.35,262.70 133.35,151.30"/>
        <lane id="B2B1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="136.45,262.70 136.45,151.30"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="12.00" length="111.40" width="3.10" shape="145.75,289.30 145.75,400.70"/>
        <lane id="B2B3_1" index="1" speed="12.00" length="111.40" width="3.10" shape="142.65,289.30 142.65,400.70"/>
        <lane id="B2B3_2" index="2" speed="12.00" length="111.40" width="3.10" shape="139.55,289.30 139.55,400.70"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="151.30,268.25 262.70,268.25"/>
        <lane id="B2C2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="151.30,271.35 262.70,271.35"/>
        <lane id="B2C2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="151.30,274.45 262.70,274.45"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="12.00" length="115.40" width="3.10" shape="124.70,421.75 9.30,421.75"/>
        <lane id="B3A3_1" index="1" speed="12.00" length="115.40" width="3.10" shape="124.70,418.65 9.30,418.65"/>
        <lane id="B3A3_2" index="2" speed="12.00" length="115.40" width="3.10" shape="124.70,415.55 9.30,415.55"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="130.25,400.70 130.25,289.30"/>
        <lane id="B3B2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="133.35,400.70 133.35,289.30"/>
        <lane id="B3B2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="136.45,400.70 136.45,289.30"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="12.00" length="115.40" width="3.10" shape="151.30,406.25 266.70,406.25"/>
        <lane id="B3C3_1" index="1" speed="12.00" length="115.40" width="3.10" shape="151.30,409.35 266.70,409.35"/>
        <lane id="B3C3_2" index="2" speed="12.00" length="115.40" width="3.10" shape="151.30,412.45 266.70,412.45"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="12.00" length="115.40" width="3.10" shape="266.70,7.75 151.30,7.75"/>
        <lane id="C0B0_1" index="1" speed="12.00" length="115.40" width="3.10" shape="266.70,4.65 151.30,4.65"/>
        <lane id="C0B0_2" index="2" speed="12.00" length="115.40" width="3.10" shape="266.70,1.55 151.30,1.55"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="12.00" length="115.40" width="3.10" shape="283.75,9.30 283.75,124.70"/>
        <lane id="C0C1_1" index="1" speed="12.00" length="115.40" width="3.10" shape="280.65,9.30 280.65,124.70"/>
        <lane id="C0C1_2" index="2" speed="12.00" length="115.40" width="3.10" shape="277.55,9.30 277.55,124.70"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="262.70,145.75 151.30,145.75"/>
        <lane id="C1B1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="262.70,142.65 151.30,142.65"/>
        <lane id="C1B1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="262.70,139.55 151.30,139.55"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="12.00" length="115.40" width="3.10" shape="268.25,124.70 268.25,9.30"/>
        <lane id="C1C0_1" index="1" speed="12.00" length="115.40" width="3.10" shape="271.35,124.70 271.35,9.30"/>
        <lane id="C1C0_2" index="2" speed="12.00" length="115.40" width="3.10" shape="274.45,124.70 274.45,9.30"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="283.75,151.30 283.75,262.70"/>
        <lane id="C1C2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="280.65,151.30 280.65,262.70"/>
        <lane id="C1C2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="277.55,151.30 277.55,262.70"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="12.00" length="111.40" width="3.10" shape="262.70,283.75 151.30,283.75"/>
        <lane id="C2B2_1" index="1" speed="12.00" length="111.40" width="3.10" shape="262.70,280.65 151.30,280.65"/>
        <lane id="C2B2_2" index="2" speed="12.00" length="111.40" width="3.10" shape="262.70,277.55 151.30,277.55"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="12.00" length="111.40" width="3.10" shape="268.25,262.70 268.25,151.30"/>
        <lane id="C2C1_1" index="1" speed="12.00" length="111.40" width="3.10" shape="271.35,262.70 271.35,151.30"/>
        <lane id="C2C1_2" index="2" speed="12.00" length="111.40" width="3.10" shape="274.45,262.70 274.45,151.30"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="12.00" length="115.40" width="3.10" shape="283.75,289.30 283.75,404.70"/>
        <lane id="C2C3_1" index="1" speed="12.00" length="115.40" width="3.10" shape="280.65,289.30 280.65,404.70"/>
        <lane id="C2C3_2" index="2" speed="12.00" length="115.40" width="3.10" shape="277.55,289.30 277.55,404.70"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="12.00" length="115.40" width="3.10" shape="266.70,421.75 151.30,421.75"/>
        <lane id="C3B3_1" index="1" speed="12.00" length="115.40" width="3.10" shape="266.70,418.65 151.30,418.65"/>
        <lane id="C3B3_2" index="2" speed="12.00" length="115.40" width="3.10" shape="266.70,415.55 151.30,415.55"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="12.00" length="115.40" width="3.10" shape="268.25,404.70 268.25,289.30"/>
        <lane id="C3C2_1" index="1" speed="12.00" length="115.40" width="3.10" shape="271.35,404.70 271.35,289.30"/>
        <lane id="C3C2_2" index="2" speed="12.00" length="115.40" width="3.10" shape="274.45,404.70 274.45,289.30"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2" intLanes=":A0_0_0 :A0_0_1 :A0_0_2 :A0_3_0 :A0_3_1 :A0_3_2" shape="-9.30,9.30 9.30,9.30 9.30,-9.30 3.62,-8.78 -1.03,-7.23 -4.65,-4.65 -7.23,-1.03 -8.78,3.62">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="138.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_12_0 :A1_13_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_8_0 :A1_9_0 :A1_9_1 :A1_9_2" shape="-9.30,151.30 9.30,151.30 9.74,149.08 10.30,148.30 11.08,147.74 12.08,147.41 13.30,147.30 13.30,128.70 11.08,128.26 10.30,127.70 9.74,126.92 9.41,125.92 9.30,124.70 -9.30,124.70">
        <request index="0"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="2"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="3"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="4"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="5"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="6"  response="111000011111" foes="111000011111" cont="0"/>
        <request index="7"  response="111000011111" foes="111000011111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000011111000" cont="0"/>
        <request index="10" response="000000000000" foes="000011111000" cont="0"/>
        <request index="11" response="000000000000" foes="000011111000" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="276.00" incLanes="A3A2_0 A3A2_1 A3A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2" intLanes=":A2_0_0 :A2_0_1 :A2_0_2 :A2_12_0 :A2_13_0 :A2_5_0 :A2_6_0 :A2_6_1 :A2_8_0 :A2_9_0 :A2_9_1 :A2_9_2" shape="-9.30,289.30 9.30,289.30 9.74,287.08 10.30,286.30 11.08,285.74 12.08,285.41 13.30,285.30 13.30,266.70 11.08,266.26 10.30,265.70 9.74,264.92 9.41,263.92 9.30,262.70 -9.30,262.70">
        <request index="0"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="2"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="3"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="4"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="5"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="6"  response="111000011111" foes="111000011111" cont="0"/>
        <request index="7"  response="111000011111" foes="111000011111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000011111000" cont="0"/>
        <request index="10" response="000000000000" foes="000011111000" cont="0"/>
        <request index="11" response="000000000000" foes="000011111000" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="414.00" incLanes="B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2" intLanes=":A3_0_0 :A3_0_1 :A3_0_2 :A3_3_0 :A3_3_1 :A3_3_2" shape="9.30,423.30 9.30,404.70 -9.30,404.70 -8.78,410.38 -7.23,415.03 -4.65,418.65 -1.03,421.23 3.62,422.78">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="138.00" y="0.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 A0B0_0 A0B0_1 A0B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_4_1 :B0_4_2 :B0_7_0 :B0_7_1 :B0_7_2 :B0_12_0 :B0_13_0" shape="128.70,13.30 147.30,13.30 147.74,11.08 148.30,10.30 149.08,9.74 150.08,9.41 151.30,9.30 151.30,-9.30 124.70,-9.30 124.70,9.30 126.92,9.74 127.70,10.30 128.26,11.08 128.59,12.08">
        <request index="0"  response="000001110000" foes="000001110000" cont="0"/>
        <request index="1"  response="111111110000" foes="111111110000" cont="0"/>
        <request index="2"  response="111111110000" foes="111111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="7"  response="000000000000" foes="000000000110" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000110" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000110" cont="0"/>
        <request index="10" response="000001110000" foes="000001110110" cont="1"/>
        <request index="11" response="000001110000" foes="000001110110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="138.00" y="138.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_20_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_6_2 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_11_2 :B1_21_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_16_2 :B1_19_0" shape="128.70,151.30 147.30,151.30 147.74,149.08 148.30,148.30 149.08,147.74 150.08,147.41 151.30,147.30 151.30,128.70 149.08,128.26 148.30,127.70 147.74,126.92 147.41,125.92 147.30,124.70 128.70,124.70 128.26,126.92 127.70,127.70 126.92,128.26 125.92,128.59 124.70,128.70 124.70,147.30 126.92,147.74 127.70,148.30 128.26,149.08 128.59,150.08">
        <request index="0"  response="00000000000000000000" foes="00000000000111000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111100001111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="11111100001111000000" cont="0"/>
        <request index="3"  response="00000000000000000000" foes="11111100001111000000" cont="0"/>
        <request index="4"  response="00000011100000000000" foes="11110011101111000000" cont="1"/>
        <request index="5"  response="00000011100000000000" foes="00000011100000000000" cont="0"/>
        <request index="6"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="7"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="8"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="9"  response="01110111100000011110" foes="01110111100000011110" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="11110000001111110000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="11110000001111110000" cont="0"/>
        <request index="13" response="00000000000000000000" foes="11110000001111110000" cont="0"/>
        <request index="14" response="00000000000000001110" foes="11110000001111001110" cont="1"/>
        <request index="15" response="00000000000000001110" foes="00000000000000001110" cont="0"/>
        <request index="16" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="17" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="18" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="19" response="00000111100111011110" foes="00000111100111011110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="138.00" y="276.00" incLanes="B3B2_0 B3B2_1 B3B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_1_2 :B2_20_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_6_2 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_11_2 :B2_21_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_16_2 :B2_19_0" shape="128.70,289.30 147.30,289.30 147.74,287.08 148.30,286.30 149.08,285.74 150.08,285.41 151.30,285.30 151.30,266.70 149.08,266.26 148.30,265.70 147.74,264.92 147.41,263.92 147.30,262.70 128.70,262.70 128.26,264.92 127.70,265.70 126.92,266.26 125.92,266.59 124.70,266.70 124.70,285.30 126.92,285.74 127.70,286.30 128.26,287.08 128.59,288.08">
        <request index="0"  response="00000000000000000000" foes="00000000000111000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111100001111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="11111100001111000000" cont="0"/>
        <request index="3"  response="00000000000000000000" foes="11111100001111000000" cont="0"/>
        <request index="4"  response="00000011100000000000" foes="11110011101111000000" cont="1"/>
        <request index="5"  response="00000011100000000000" foes="00000011100000000000" cont="0"/>
        <request index="6"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="7"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="8"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="9"  response="01110111100000011110" foes="01110111100000011110" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="11110000001111110000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="11110000001111110000" cont="0"/>
        <request index="13" response="00000000000000000000" foes="11110000001111110000" cont="0"/>
        <request index="14" response="00000000000000001110" foes="11110000001111001110" cont="1"/>
        <request index="15" response="00000000000000001110" foes="00000000000000001110" cont="0"/>
        <request index="16" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="17" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="18" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="19" response="00000111100111011110" foes="00000111100111011110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="138.00" y="414.00" incLanes="C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 B2B3_2 A3B3_0 A3B3_1 A3B3_2" intLanes=":B3_0_0 :B3_0_1 :B3_0_2 :B3_12_0 :B3_13_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_8_0 :B3_9_0 :B3_9_1 :B3_9_2" shape="151.30,423.30 151.30,404.70 149.08,404.26 148.30,403.70 147.74,402.92 147.41,401.92 147.30,400.70 128.70,400.70 128.26,402.92 127.70,403.70 126.92,404.26 125.92,404.59 124.70,404.70 124.70,423.30">
        <request index="0"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="2"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="3"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="4"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="5"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="6"  response="111000011111" foes="111000011111" cont="0"/>
        <request index="7"  response="111000011111" foes="111000011111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000011111000" cont="0"/>
        <request index="10" response="000000000000" foes="000011111000" cont="0"/>
        <request index="11" response="000000000000" foes="000011111000" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="276.00" y="0.00" incLanes="C1C0_0 C1C0_1 C1C0_2 B0C0_0 B0C0_1 B0C0_2" intLanes=":C0_0_0 :C0_0_1 :C0_0_2 :C0_3_0 :C0_3_1 :C0_3_2" shape="266.70,9.30 285.30,9.30 284.78,3.62 283.23,-1.03 280.65,-4.65 277.03,-7.23 272.38,-8.78 266.70,-9.30">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="276.00" y="138.00" incLanes="C2C1_0 C2C1_1 C2C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_1_2 :C1_4_0 :C1_4_1 :C1_4_2 :C1_12_0 :C1_13_0 :C1_9_0 :C1_10_0 :C1_10_1" shape="266.70,151.30 285.30,151.30 285.30,124.70 266.70,124.70 266.26,126.92 265.70,127.70 264.92,128.26 263.92,128.59 262.70,128.70 262.70,147.30 264.92,147.74 265.70,148.30 266.26,149.08 266.59,150.08">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="111110000000" cont="0"/>
        <request index="2"  response="000000000000" foes="111110000000" cont="0"/>
        <request index="3"  response="000000000000" foes="111110000000" cont="0"/>
        <request index="4"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="7"  response="000000001110" foes="110000001110" cont="1"/>
        <request index="8"  response="000000001110" foes="110000001110" cont="1"/>
        <request index="9"  response="000000001110" foes="000000001110" cont="0"/>
        <request index="10" response="000111111110" foes="000111111110" cont="0"/>
        <request index="11" response="000111111110" foes="000111111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="276.00" y="276.00" incLanes="C3C2_0 C3C2_1 C3C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_1_2 :C2_4_0 :C2_4_1 :C2_4_2 :C2_12_0 :C2_13_0 :C2_9_0 :C2_10_0 :C2_10_1" shape="266.70,289.30 285.30,289.30 285.30,262.70 266.70,262.70 266.26,264.92 265.70,265.70 264.92,266.26 263.92,266.59 262.70,266.70 262.70,285.30 264.92,285.74 265.70,286.30 266.26,287.08 266.59,288.08">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="111110000000" cont="0"/>
        <request index="2"  response="000000000000" foes="111110000000" cont="0"/>
        <request index="3"  response="000000000000" foes="111110000000" cont="0"/>
        <request index="4"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="7"  response="000000001110" foes="110000001110" cont="1"/>
        <request index="8"  response="000000001110" foes="110000001110" cont="1"/>
        <request index="9"  response="000000001110" foes="000000001110" cont="0"/>
        <request index="10" response="000111111110" foes="000111111110" cont="0"/>
        <request index="11" response="000111111110" foes="000111111110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="276.00" y="414.00" incLanes="C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2" intLanes=":C3_0_0 :C3_0_1 :C3_0_2 :C3_3_0 :C3_3_1 :C3_3_2" shape="285.30,404.70 266.70,404.70 266.70,423.30 272.38,422.78 277.03,421.23 280.65,418.65 283.23,415.03 284.78,410.38">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>

    <junction id=":A1_12_0" type="internal" x="-0.89" y="145.75" incLanes=":A1_3_0 A0A1_0 A0A1_1 A0A1_2" intLanes=":A1_6_0 :A1_6_1 :A1_9_0 :A1_9_1 :A1_9_2"/>
    <junction id=":A1_13_0" type="internal" x="-0.89" y="146.69" incLanes=":A1_3_1 A0A1_0 A0A1_1 A0A1_2" intLanes=":A1_6_0 :A1_6_1 :A1_9_0 :A1_9_1 :A1_9_2"/>
    <junction id=":A2_12_0" type="internal" x="-0.89" y="283.75" incLanes=":A2_3_0 A1A2_0 A1A2_1 A1A2_2" intLanes=":A2_6_0 :A2_6_1 :A2_9_0 :A2_9_1 :A2_9_2"/>
    <junction id=":A2_13_0" type="internal" x="-0.89" y="284.69" incLanes=":A2_3_1 A1A2_0 A1A2_1 A1A2_2" intLanes=":A2_6_0 :A2_6_1 :A2_9_0 :A2_9_1 :A2_9_2"/>
    <junction id=":B0_12_0" type="internal" x="130.25" y="-0.89" incLanes=":B0_10_0 C0B0_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_4_0 :B0_4_1 :B0_4_2"/>
    <junction id=":B0_13_0" type="internal" x="129.31" y="-0.89" incLanes=":B0_10_1 C0B0_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_4_0 :B0_4_1 :B0_4_2"/>
    <junction id=":B1_20_0" type="internal" x="137.11" y="146.69" incLanes=":B1_4_0 B0B1_0 B0B1_1 B0B1_2" intLanes=":B1_6_0 :B1_6_1 :B1_6_2 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_11_2 :B1_16_0 :B1_16_1 :B1_16_2 :B1_19_0"/>
    <junction id=":B1_21_0" type="internal" x="138.89" y="129.31" incLanes=":B1_14_0 B2B1_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_9_0 :B1_16_0 :B1_16_1 :B1_16_2 :B1_19_0"/>
    <junction id=":B2_20_0" type="internal" x="137.11" y="284.69" incLanes=":B2_4_0 B1B2_0 B1B2_1 B1B2_2" intLanes=":B2_6_0 :B2_6_1 :B2_6_2 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_11_2 :B2_16_0 :B2_16_1 :B2_16_2 :B2_19_0"/>
    <junction id=":B2_21_0" type="internal" x="138.89" y="267.31" incLanes=":B2_14_0 B3B2_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_1_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_9_0 :B2_16_0 :B2_16_1 :B2_16_2 :B2_19_0"/>
    <junction id=":B3_12_0" type="internal" x="145.75" y="414.89" incLanes=":B3_3_0 A3B3_0 A3B3_1 A3B3_2" intLanes=":B3_6_0 :B3_6_1 :B3_9_0 :B3_9_1 :B3_9_2"/>
    <junction id=":B3_13_0" type="internal" x="146.69" y="414.89" incLanes=":B3_3_1 A3B3_0 A3B3_1 A3B3_2" intLanes=":B3_6_0 :B3_6_1 :B3_9_0 :B3_9_1 :B3_9_2"/>
    <junction id=":C1_12_0" type="internal" x="276.89" y="130.25" incLanes=":C1_7_0 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_1_2 :C1_10_0 :C1_10_1"/>
    <junction id=":C1_13_0" type="internal" x="276.89" y="129.31" incLanes=":C1_7_1 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_1_2 :C1_10_0 :C1_10_1"/>
    <junction id=":C2_12_0" type="internal" x="276.89" y="268.25" incLanes=":C2_7_0 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_1_2 :C2_10_0 :C2_10_1"/>
    <junction id=":C2_13_0" type="internal" x="276.89" y="267.31" incLanes=":C2_7_1 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_1_2 :C2_10_0 :C2_10_1"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_9_2" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_7_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_7_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_7_2" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="1" via=":B0_10_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_10_1" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_0_2" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="2" toLane="2" via=":A2_9_2" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_15_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_16_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_16_2" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_0_2" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_1" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_3_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_3_1" dir="r" state="M"/>
    <connection from="A2A3" to="A3B3" fromLane="2" toLane="2" via=":A3_3_2" dir="r" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_15_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_16_2" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="2" toLane="2" via=":A2_0_2" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="1" via=":A2_3_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="2" via=":A2_3_1" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_9_0" dir="s" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_9_1" dir="s" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="2" toLane="2" via=":B3_9_2" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_3_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_3_1" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_3_2" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_11_2" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_14_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_3_1" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_3_2" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_6_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_6_1" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_1_1" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_11_2" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_14_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_10_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_10_1" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_5_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_6_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_6_1" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_2" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_4_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_6_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="2" via=":B3_6_1" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_10_1" dir="l" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" dir="l" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_0_2" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="2" toLane="2" via=":B2_1_2" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_4_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_3_1" dir="r" state="M"/>
    <connection from="B3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_3_2" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_1" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_4_2" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_4_2" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_7_1" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_6_2" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_9_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="2" toLane="2" via=":C0_0_2" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_1" dir="s" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_4_2" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_7_1" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_6_2" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_9_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_2" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="l" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_1" dir="l" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_0_2" dir="l" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="2" toLane="2" via=":B3_0_2" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_3_1" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_2" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="1" toLane="2" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_12_0" dir="l" state="m"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="1" toLane="2" via=":A2_13_0" dir="l" state="m"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_6" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2A1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_10" to="B0B1" fromLane="0" toLane="1" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_10" to="B0B1" fromLane="1" toLane="2" via=":B0_13_0" dir="l" state="m"/>
    <connection from=":B0_13" to="B0B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="2" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="2" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="2" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="1" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="1" toLane="2" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="1" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="1" toLane="2" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="1" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="1" toLane="2" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="2" toLane="2" dir="r" state="M"/>

</net>
