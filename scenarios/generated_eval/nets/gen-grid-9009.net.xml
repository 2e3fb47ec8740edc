<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,310.00,310.00" origBoundary="0.00,0.00,310.00,310.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.82" length="17.50" width="3.10" shape="-4.65,6.20 -3.97,1.45 -1.94,-1.94 1.45,-3.97 6.20,-4.65"/>
        <lane id=":A0_0_1" index="1" speed="7.54" length="12.50" width="3.10" shape="-1.55,6.20 -1.07,2.81 0.39,0.39 2.81,-1.07 6.20,-1.55"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.84" length="2.50" width="3.10" shape="6.20,4.65 5.52,4.75 5.04,5.04 4.75,5.52 4.65,6.20"/>
        <lane id=":A0_2_1" index="1" speed="5.98" length="7.50" width="3.10" shape="6.20,1.55 4.17,1.84 2.71,2.71 1.84,4.17 1.55,6.20"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.68" width="3.10" shape="-6.20,6.20 -3.10,6.20 0.00,6.20 3.10,6.20 6.20,6.20 6.20,3.10 6.20,0.00 6.20,-3.10 6.20,-6.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="15.00" length="20.40" width="3.10" shape="-4.65,165.20 -4.65,144.80"/>
        <lane id=":A1_0_1" index="1" speed="15.00" length="20.40" width="3.10" shape="-1.55,165.20 -1.55,144.80"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.16" length="4.66" width="3.10" shape="-1.55,165.20 -0.89,160.59"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.16" length="14.29" width="3.10" shape="-0.89,160.59 -0.82,160.06 1.39,156.39 5.06,154.18 10.20,153.45"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.47" length="8.95" width="3.10" shape="10.20,159.65 7.77,160.00 6.04,161.04 5.00,162.77 4.65,165.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.16" length="18.95" width="3.10" shape="10.20,156.55 5.06,155.82 1.39,153.61 -0.82,149.94 -1.55,144.80"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="4.65,144.80 5.00,147.23 6.04,148.96 7.77,150.00 10.20,150.35"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="15.00" length="20.40" width="3.10" shape="4.65,144.80 4.65,165.20"/>
        <lane id=":A1_6_1" index="1" speed="15.00" length="20.40" width="3.10" shape="1.55,144.80 1.55,165.20"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.64" width="3.10" shape="-6.20,165.20 -3.10,165.20 0.00,165.20 3.10,165.20 6.20,165.20 10.20,161.20 10.20,158.10 10.20,155.00 10.20,151.90 10.20,148.80 6.20,144.80 3.10,144.80 0.00,144.80 -3.10,144.80 -6.20,144.80"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="8.82" length="17.50" width="3.10" shape="6.20,314.65 1.45,313.97 -1.94,311.94 -3.97,308.55 -4.65,303.80"/>
        <lane id=":A2_0_1" index="1" speed="7.54" length="12.50" width="3.10" shape="6.20,311.55 2.81,311.07 0.39,309.61 -1.07,307.19 -1.55,303.80"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="3.84" length="2.50" width="3.10" shape="4.65,303.80 4.75,304.48 5.04,304.96 5.52,305.25 6.20,305.35"/>
        <lane id=":A2_2_1" index="1" speed="5.98" length="7.50" width="3.10" shape="1.55,303.80 1.84,305.83 2.71,307.29 4.17,308.16 6.20,308.45"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.68" width="3.10" shape="6.20,316.20 6.20,313.10 6.20,310.00 6.20,306.90 6.20,303.80 3.10,303.80 0.00,303.80 -3.10,303.80 -6.20,303.80"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="150.35,10.20 150.00,7.77 148.96,6.04 147.23,5.00 144.80,4.65"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.16" length="18.95" width="3.10" shape="153.45,10.20 154.18,5.06 156.39,1.39 160.06,-0.82 165.20,-1.55"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.47" length="8.95" width="3.10" shape="165.20,4.65 162.77,5.00 161.04,6.04 160.00,7.77 159.65,10.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="15.00" length="20.40" width="3.10" shape="165.20,4.65 144.80,4.65"/>
        <lane id=":B0_3_1" index="1" speed="15.00" length="20.40" width="3.10" shape="165.20,1.55 144.80,1.55"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="15.00" length="20.40" width="3.10" shape="144.80,-4.65 165.20,-4.65"/>
        <lane id=":B0_5_1" index="1" speed="15.00" length="20.40" width="3.10" shape="144.80,-1.55 165.20,-1.55"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.16" length="4.66" width="3.10" shape="144.80,-1.55 149.41,-0.89"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.16" length="14.29" width="3.10" shape="149.41,-0.89 149.94,-0.82 153.61,1.39 155.82,5.06 156.55,10.20"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.64" width="3.10" shape="148.80,10.20 151.90,10.20 155.00,10.20 158.10,10.20 161.20,10.20 165.20,6.20 165.20,3.10 165.20,0.00 165.20,-3.10 165.20,-6.20 144.80,-6.20 144.80,-3.10 144.80,0.00 144.80,3.10 144.80,6.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="150.35,165.20 150.00,162.77 148.96,161.04 147.23,160.00 144.80,159.65"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="15.00" length="20.40" width="3.10" shape="150.35,165.20 150.35,144.80"/>
        <lane id=":B1_1_1" index="1" speed="15.00" length="20.40" width="3.10" shape="153.45,165.20 153.45,144.80"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.16" length="4.66" width="3.10" shape="153.45,165.20 154.11,160.59"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.16" length="14.29" width="3.10" shape="154.11,160.59 154.18,160.06 156.39,156.39 160.06,154.18 165.20,153.45"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.47" length="8.95" width="3.10" shape="165.20,159.65 162.77,160.00 161.04,161.04 160.00,162.77 159.65,165.20"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="15.00" length="20.40" width="3.10" shape="165.20,159.65 144.80,159.65"/>
        <lane id=":B1_5_1" index="1" speed="15.00" length="20.40" width="3.10" shape="165.20,156.55 144.80,156.55"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.16" length="18.95" width="3.10" shape="165.20,156.55 160.06,155.82 156.39,153.61 154.18,149.94 153.45,144.80"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.47" length="8.95" width="3.10" shape="159.65,144.80 160.00,147.23 161.04,148.96 162.77,150.00 165.20,150.35"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="15.00" length="20.40" width="3.10" shape="159.65,144.80 159.65,165.20"/>
        <lane id=":B1_9_1" index="1" speed="15.00" length="20.40" width="3.10" shape="156.55,144.80 156.55,165.20"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.16" length="4.66" width="3.10" shape="156.55,144.80 155.89,149.41"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.16" length="14.29" width="3.10" shape="155.89,149.41 155.82,149.94 153.61,153.61 149.94,155.82 144.80,156.55"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.47" length="8.95" width="3.10" shape="144.80,150.35 147.23,150.00 148.96,148.96 150.00,147.23 150.35,144.80"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="15.00" length="20.40" width="3.10" shape="144.80,150.35 165.20,150.35"/>
        <lane id=":B1_13_1" index="1" speed="15.00" length="20.40" width="3.10" shape="144.80,153.45 165.20,153.45"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.16" length="18.95" width="3.10" shape="144.80,153.45 149.94,154.18 153.61,156.39 155.82,160.06 156.55,165.20"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="16.10" width="3.10" shape="148.80,165.20 151.90,165.20 155.00,165.20 158.10,165.20 161.20,165.20 165.20,161.20 165.20,158.10 165.20,155.00 165.20,151.90 165.20,148.80 161.20,144.80 158.10,144.80 155.00,144.80 151.90,144.80 148.80,144.80 144.80,148.80 144.80,151.90 144.80,155.00 144.80,158.10 144.80,161.20"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="15.00" length="20.40" width="3.10" shape="165.20,314.65 144.80,314.65"/>
        <lane id=":B2_0_1" index="1" speed="15.00" length="20.40" width="3.10" shape="165.20,311.55 144.80,311.55"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="9.16" length="4.66" width="3.10" shape="165.20,311.55 160.59,310.89"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.16" length="14.29" width="3.10" shape="160.59,310.89 160.06,310.82 156.39,308.61 154.18,304.94 153.45,299.80"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.47" length="8.95" width="3.10" shape="159.65,299.80 160.00,302.23 161.04,303.96 162.77,305.00 165.20,305.35"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="9.16" length="18.95" width="3.10" shape="156.55,299.80 155.82,304.94 153.61,308.61 149.94,310.82 144.80,311.55"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="144.80,305.35 147.23,305.00 148.96,303.96 150.00,302.23 150.35,299.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="15.00" length="20.40" width="3.10" shape="144.80,305.35 165.20,305.35"/>
        <lane id=":B2_6_1" index="1" speed="15.00" length="20.40" width="3.10" shape="144.80,308.45 165.20,308.45"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.64" width="3.10" shape="165.20,316.20 165.20,313.10 165.20,310.00 165.20,306.90 165.20,303.80 161.20,299.80 158.10,299.80 155.00,299.80 151.90,299.80 148.80,299.80 144.80,303.80 144.80,306.90 144.80,310.00 144.80,313.10 144.80,316.20"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="3.84" length="2.50" width="3.10" shape="305.35,6.20 305.25,5.52 304.96,5.04 304.48,4.75 303.80,4.65"/>
        <lane id=":C0_0_1" index="1" speed="5.98" length="7.50" width="3.10" shape="308.45,6.20 308.16,4.17 307.29,2.71 305.83,1.84 303.80,1.55"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.82" length="17.50" width="3.10" shape="303.80,-4.65 308.55,-3.97 311.94,-1.94 313.97,1.45 314.65,6.20"/>
        <lane id=":C0_2_1" index="1" speed="7.54" length="12.50" width="3.10" shape="303.80,-1.55 307.19,-1.07 309.61,0.39 311.07,2.81 311.55,6.20"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.68" width="3.10" shape="303.80,6.20 306.90,6.20 310.00,6.20 313.10,6.20 316.20,6.20 303.80,-6.20 303.80,-3.10 303.80,0.00 303.80,3.10 303.80,6.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="305.35,165.20 305.00,162.77 303.96,161.04 302.23,160.00 299.80,159.65"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="15.00" length="20.40" width="3.10" shape="305.35,165.20 305.35,144.80"/>
        <lane id=":C1_1_1" index="1" speed="15.00" length="20.40" width="3.10" shape="308.45,165.20 308.45,144.80"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="15.00" length="20.40" width="3.10" shape="314.65,144.80 314.65,165.20"/>
        <lane id=":C1_3_1" index="1" speed="15.00" length="20.40" width="3.10" shape="311.55,144.80 311.55,165.20"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.16" length="4.66" width="3.10" shape="311.55,144.80 310.89,149.41"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.16" length="14.29" width="3.10" shape="310.89,149.41 310.82,149.94 308.61,153.61 304.94,155.82 299.80,156.55"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.47" length="8.95" width="3.10" shape="299.80,150.35 302.23,150.00 303.96,148.96 305.00,147.23 305.35,144.80"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.16" length="18.95" width="3.10" shape="299.80,153.45 304.94,154.18 308.61,156.39 310.82,160.06 311.55,165.20"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="15.64" width="3.10" shape="303.80,165.20 306.90,165.20 310.00,165.20 313.10,165.20 316.20,165.20 316.20,144.80 313.10,144.80 310.00,144.80 306.90,144.80 303.80,144.80 299.80,148.80 299.80,151.90 299.80,155.00 299.80,158.10 299.80,161.20"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="8.82" length="17.50" width="3.10" shape="314.65,303.80 313.97,308.55 311.94,311.94 308.55,313.97 303.80,314.65"/>
        <lane id=":C2_0_1" index="1" speed="7.54" length="12.50" width="3.10" shape="311.55,303.80 311.07,307.19 309.61,309.61 307.19,311.07 303.80,311.55"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="3.84" length="2.50" width="3.10" shape="303.80,305.35 304.48,305.25 304.96,304.96 305.25,304.48 305.35,303.80"/>
        <lane id=":C2_2_1" index="1" speed="5.98" length="7.50" width="3.10" shape="303.80,308.45 305.83,308.16 307.29,307.29 308.16,305.83 308.45,303.80"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.68" width="3.10" shape="316.20,303.80 313.10,303.80 310.00,303.80 306.90,303.80 303.80,303.80 303.80,306.90 303.80,310.00 303.80,313.10 303.80,316.20"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="15.00" length="138.60" width="3.10" shape="4.65,6.20 4.65,144.80"/>
        <lane id="A0A1_1" index="1" speed="15.00" length="138.60" width="3.10" shape="1.55,6.20 1.55,144.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="15.00" length="138.60" width="3.10" shape="6.20,-4.65 144.80,-4.65"/>
        <lane id="A0B0_1" index="1" speed="15.00" length="138.60" width="3.10" shape="6.20,-1.55 144.80,-1.55"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="15.00" length="138.60" width="3.10" shape="-4.65,144.80 -4.65,6.20"/>
        <lane id="A1A0_1" index="1" speed="15.00" length="138.60" width="3.10" shape="-1.55,144.80 -1.55,6.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="15.00" length="138.60" width="3.10" shape="4.65,165.20 4.65,303.80"/>
        <lane id="A1A2_1" index="1" speed="15.00" length="138.60" width="3.10" shape="1.55,165.20 1.55,303.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="15.00" length="134.60" width="3.10" shape="10.20,150.35 144.80,150.35"/>
        <lane id="A1B1_1" index="1" speed="15.00" length="134.60" width="3.10" shape="10.20,153.45 144.80,153.45"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="15.00" length="138.60" width="3.10" shape="-4.65,303.80 -4.65,165.20"/>
        <lane id="A2A1_1" index="1" speed="15.00" length="138.60" width="3.10" shape="-1.55,303.80 -1.55,165.20"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="15.00" length="138.60" width="3.10" shape="6.20,305.35 144.80,305.35"/>
        <lane id="A2B2_1" index="1" speed="15.00" length="138.60" width="3.10" shape="6.20,308.45 144.80,308.45"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="15.00" length="138.60" width="3.10" shape="144.80,4.65 6.20,4.65"/>
        <lane id="B0A0_1" index="1" speed="15.00" length="138.60" width="3.10" shape="144.80,1.55 6.20,1.55"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="15.00" length="134.60" width="3.10" shape="159.65,10.20 159.65,144.80"/>
        <lane id="B0B1_1" index="1" speed="15.00" length="134.60" width="3.10" shape="156.55,10.20 156.55,144.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="15.00" length="138.60" width="3.10" shape="165.20,-4.65 303.80,-4.65"/>
        <lane id="B0C0_1" index="1" speed="15.00" length="138.60" width="3.10" shape="165.20,-1.55 303.80,-1.55"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="15.00" length="134.60" width="3.10" shape="144.80,159.65 10.20,159.65"/>
        <lane id="B1A1_1" index="1" speed="15.00" length="134.60" width="3.10" shape="144.80,156.55 10.20,156.55"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="15.00" length="134.60" width="3.10" shape="150.35,144.80 150.35,10.20"/>
        <lane id="B1B0_1" index="1" speed="15.00" length="134.60" width="3.10" shape="153.45,144.80 153.45,10.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="15.00" length="134.60" width="3.10" shape="159.65,165.20 159.65,299.80"/>
        <lane id="B1B2_1" index="1" speed="15.00" length="134.60" width="3.10" shape="156.55,165.20 156.55,299.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="15.00" length="134.60" width="3.10" shape="165.20,150.35 299.80,150.35"/>
        <lane id="B1C1_1" index="1" speed="15.00" length="134.60" width="3.10" shape="165.20,153.45 299.80,153.45"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="15.00" length="138.60" width="3.10" shape="144.80,314.65 6.20,314.65"/>
        <lane id="B2A2_1" index="1" speed="15.00" length="138.60" width="3.10" shape="144.80,311.55 6.20,311.55"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="15.00" length="134.60" width="3.10" shape="150.35,299.80 150.35,165.20"/>
        <lane id="B2B1_1" index="1" speed="15.00" length="134.60" width="3.10" shape="153.45,299.80 153.45,165.20"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="15.00" length="138.60" width="3.10" shape="165.20,305.35 303.80,305.35"/>
        <lane id="B2C2_1" index="1" speed="15.00" length="138.60" width="3.10" shape="165.20,308.45 303.80,308.45"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="15.00" length="138.60" width="3.10" shape="303.80,4.65 165.20,4.65"/>
        <lane id="C0B0_1" index="1" speed="15.00" length="138.60" width="3.10" shape="303.80,1.55 165.20,1.55"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="15.00" length="138.60" width="3.10" shape="314.65,6.20 314.65,144.80"/>
        <lane id="C0C1_1" index="1" speed="15.00" length="138.60" width="3.10" shape="311.55,6.20 311.55,144.80"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="15.00" length="134.60" width="3.10" shape="299.80,159.65 165.20,159.65"/>
        <lane id="C1B1_1" index="1" speed="15.00" length="134.60" width="3.10" shape="299.80,156.55 165.20,156.55"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="15.00" length="138.60" width="3.10" shape="305.35,144.80 305.35,6.20"/>
        <lane id="C1C0_1" index="1" speed="15.00" length="138.60" width="3.10" shape="308.45,144.80 308.45,6.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="15.00" length="138.60" width="3.10" shape="314.65,165.20 314.65,303.80"/>
        <lane id="C1C2_1" index="1" speed="15.00" length="138.60" width="3.10" shape="311.55,165.20 311.55,303.80"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="15.00" length="138.60" width="3.10" shape="303.80,314.65 165.20,314.65"/>
        <lane id="C2B2_1" index="1" speed="15.00" length="138.60" width="3.10" shape="303.80,311.55 165.20,311.55"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="15.00" length="138.60" width="3.10" shape="305.35,303.80 305.35,165.20"/>
        <lane id="C2C1_1" index="1" speed="15.00" length="138.60" width="3.10" shape="308.45,303.80 308.45,165.20"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.20,6.20 6.20,6.20 6.20,-6.20 2.41,-5.86 -0.69,-4.82 -3.10,-3.10 -4.82,-0.69 -5.86,2.41">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="155.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_8_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1" shape="-6.20,165.20 6.20,165.20 6.64,162.98 7.20,162.20 7.98,161.64 8.98,161.31 10.20,161.20 10.20,148.80 7.98,148.36 7.20,147.80 6.64,147.02 6.31,146.02 6.20,144.80 -6.20,144.80">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="310.00" incLanes="B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_2_1" shape="6.20,316.20 6.20,303.80 -6.20,303.80 -5.86,307.59 -4.82,310.69 -3.10,313.10 -0.69,314.82 2.41,315.86">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="155.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_3_1 :B0_5_0 :B0_5_1 :B0_8_0" shape="148.80,10.20 161.20,10.20 161.64,7.98 162.20,7.20 162.98,6.64 163.98,6.31 165.20,6.20 165.20,-6.20 144.80,-6.20 144.80,6.20 147.02,6.64 147.80,7.20 148.36,7.98 148.69,8.98">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="155.00" y="155.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_17_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_15_0" shape="148.80,165.20 161.20,165.20 161.64,162.98 162.20,162.20 162.98,161.64 163.98,161.31 165.20,161.20 165.20,148.80 162.98,148.36 162.20,147.80 161.64,147.02 161.31,146.02 161.20,144.80 148.80,144.80 148.36,147.02 147.80,147.80 147.02,148.36 146.02,148.69 144.80,148.80 144.80,161.20 147.02,161.64 147.80,162.20 148.36,162.98 148.69,163.98">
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
    <junction id="B2" type="priority" x="155.00" y="310.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="165.20,316.20 165.20,303.80 162.98,303.36 162.20,302.80 161.64,302.02 161.31,301.02 161.20,299.80 148.80,299.80 148.36,302.02 147.80,302.80 147.02,303.36 146.02,303.69 144.80,303.80 144.80,316.20">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="310.00" y="0.00" incLanes="C1C0_0 C1C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_2_1" shape="303.80,6.20 316.20,6.20 315.86,2.41 314.82,-0.69 313.10,-3.10 310.69,-4.82 307.59,-5.86 303.80,-6.20">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="310.00" y="155.00" incLanes="C2C1_0 C2C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_8_0 :C1_6_0 :C1_7_0" shape="303.80,165.20 316.20,165.20 316.20,144.80 303.80,144.80 303.36,147.02 302.80,147.80 302.02,148.36 301.02,148.69 299.80,148.80 299.80,161.20 302.02,161.64 302.80,162.20 303.36,162.98 303.69,163.98">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="310.00" y="310.00" incLanes="C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_2_1" shape="316.20,303.80 303.80,303.80 303.80,316.20 307.59,315.86 310.69,314.82 313.10,313.10 314.82,310.69 315.86,307.59">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_8_0" type="internal" x="-0.89" y="160.59" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_6_0 :A1_6_1"/>
    <junction id=":B0_8_0" type="internal" x="149.41" y="-0.89" incLanes=":B0_7_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_3_1"/>
    <junction id=":B1_16_0" type="internal" x="154.11" y="160.59" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="155.89" y="149.41" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B2_8_0" type="internal" x="160.59" y="310.89" incLanes=":B2_2_0 A2B2_0 A2B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":C1_8_0" type="internal" x="310.89" y="149.41" incLanes=":C1_5_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_7_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_1" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_1" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_1" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_1" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>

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
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="1" toLane="1" dir="r" state="M"/>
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
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="1" dir="r" state="M"/>

    <connection from=":A0_w0" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
