<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,273.00,91.00" origBoundary="0.00,0.00,273.00,91.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-1.60,3.20 -1.30,1.10 -0.40,-0.40 1.10,-1.30 3.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="3.20,1.60 2.50,1.70 2.00,2.00 1.70,2.50 1.60,3.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="3.20,92.60 1.10,92.30 -0.40,91.40 -1.30,89.90 -1.60,87.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="1.60,87.80 1.70,88.50 2.00,89.00 2.50,89.30 3.20,89.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.40,7.20 89.05,4.75 88.00,3.00 86.25,1.95 83.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="89.40,7.20 89.95,3.35 91.60,0.60 94.35,-1.05 98.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="98.20,1.60 95.75,1.95 94.00,3.00 92.95,4.75 92.60,7.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.00" length="14.40" width="3.20" shape="98.20,1.60 83.80,1.60"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.00" length="14.40" width="3.20" shape="83.80,-1.60 98.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="83.80,-1.60 87.65,-1.05 90.40,0.60 92.05,3.35 92.60,7.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="13.00" length="14.40" width="3.20" shape="98.20,92.60 83.80,92.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="98.20,92.60 94.35,92.05 91.60,90.40 89.95,87.65 89.40,83.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="92.60,83.80 92.95,86.25 94.00,88.00 95.75,89.05 98.20,89.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="92.60,83.80 92.05,87.65 90.40,90.40 87.65,92.05 83.80,92.60"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="83.80,89.40 86.25,89.05 88.00,88.00 89.05,86.25 89.40,83.80"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.00" length="14.40" width="3.20" shape="83.80,89.40 98.20,89.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="180.40,7.20 180.05,4.75 179.00,3.00 177.25,1.95 174.80,1.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="180.40,7.20 180.95,3.35 182.60,0.60 185.35,-1.05 189.20,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.20,1.60 186.75,1.95 185.00,3.00 183.95,4.75 183.60,7.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.00" length="14.40" width="3.20" shape="189.20,1.60 174.80,1.60"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.00" length="14.40" width="3.20" shape="174.80,-1.60 189.20,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="174.80,-1.60 178.65,-1.05 181.40,0.60 183.05,3.35 183.60,7.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="13.00" length="14.40" width="3.20" shape="189.20,92.60 174.80,92.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="189.20,92.60 185.35,92.05 182.60,90.40 180.95,87.65 180.40,83.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="183.60,83.80 183.95,86.25 185.00,88.00 186.75,89.05 189.20,89.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="183.60,83.80 183.05,87.65 181.40,90.40 178.65,92.05 174.80,92.60"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="174.80,89.40 177.25,89.05 179.00,88.00 180.05,86.25 180.40,83.80"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.00" length="14.40" width="3.20" shape="174.80,89.40 189.20,89.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="3.90" length="2.58" width="3.20" shape="271.40,3.20 271.30,2.50 271.00,2.00 270.50,1.70 269.80,1.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="6.08" length="7.74" width="3.20" shape="269.80,-1.60 271.90,-1.30 273.40,-0.40 274.30,1.10 274.60,3.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="274.60,87.80 274.30,89.90 273.40,91.40 271.90,92.30 269.80,92.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="269.80,89.40 270.50,89.30 271.00,89.00 271.30,88.50 271.40,87.80"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.00" length="84.60" width="3.20" shape="1.60,3.20 1.60,87.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.00" length="80.60" width="3.20" shape="3.20,-1.60 83.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.00" length="84.60" width="3.20" shape="-1.60,87.80 -1.60,3.20"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.00" length="80.60" width="3.20" shape="3.20,89.40 83.80,89.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.00" length="80.60" width="3.20" shape="83.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.00" length="76.60" width="3.20" shape="92.60,7.20 92.60,83.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.00" length="76.60" width="3.20" shape="98.20,-1.60 174.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.00" length="80.60" width="3.20" shape="83.80,92.60 3.20,92.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.00" length="76.60" width="3.20" shape="89.40,83.80 89.40,7.20"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.00" length="76.60" width="3.20" shape="98.20,89.40 174.80,89.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.00" length="76.60" width="3.20" shape="174.80,1.60 98.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.00" length="76.60" width="3.20" shape="183.60,7.20 183.60,83.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.00" length="80.60" width="3.20" shape="189.20,-1.60 269.80,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.00" length="76.60" width="3.20" shape="174.80,92.60 98.20,92.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.00" length="76.60" width="3.20" shape="180.40,83.80 180.40,7.20"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.00" length="80.60" width="3.20" shape="189.20,89.40 269.80,89.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.00" length="80.60" width="3.20" shape="269.80,1.60 189.20,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.00" length="84.60" width="3.20" shape="274.60,3.20 274.60,87.80"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.00" length="80.60" width="3.20" shape="269.80,92.60 189.20,92.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.00" length="84.60" width="3.20" shape="271.40,87.80 271.40,3.20"/>
    </edge>

    <junction id="A0" type="right_before_left" x="0.00" y="0.00" incLanes="A1A0_0 B0A0_0" intLanes=":A0_0_0 :A0_1_0" shape="-3.20,3.20 3.20,3.20 3.20,-3.20 -0.36,-2.49 -1.60,-1.60 -2.49,-0.36 -3.02,1.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="right_before_left" x="0.00" y="91.00" incLanes="B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_1_0" shape="3.20,94.20 3.20,87.80 -3.20,87.80 -2.49,91.36 -1.60,92.60 -0.36,93.49 1.24,94.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="right_before_left" x="91.00" y="0.00" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0" shape="87.80,7.20 94.20,7.20 94.64,4.98 95.20,4.20 95.98,3.64 96.98,3.31 98.20,3.20 98.20,-3.20 83.80,-3.20 83.80,3.20 86.02,3.64 86.80,4.20 87.36,4.98 87.69,5.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="B1" type="right_before_left" x="91.00" y="91.00" incLanes="C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="98.20,94.20 98.20,87.80 95.98,87.36 95.20,86.80 94.64,86.02 94.31,85.02 94.20,83.80 87.80,83.80 87.36,86.02 86.80,86.80 86.02,87.36 85.02,87.69 83.80,87.80 83.80,94.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="C0" type="right_before_left" x="182.00" y="0.00" incLanes="C1C0_0 D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0" shape="178.80,7.20 185.20,7.20 185.64,4.98 186.20,4.20 186.98,3.64 187.98,3.31 189.20,3.20 189.20,-3.20 174.80,-3.20 174.80,3.20 177.02,3.64 177.80,4.20 178.36,4.98 178.69,5.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="C1" type="right_before_left" x="182.00" y="91.00" incLanes="D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0" shape="189.20,94.20 189.20,87.80 186.98,87.36 186.20,86.80 185.64,86.02 185.31,85.02 185.20,83.80 178.80,83.80 178.36,86.02 177.80,86.80 177.02,87.36 176.02,87.69 174.80,87.80 174.80,94.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="D0" type="right_before_left" x="273.00" y="0.00" incLanes="D1D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0" shape="269.80,3.20 276.20,3.20 275.49,-0.36 274.60,-1.60 273.36,-2.49 271.76,-3.02 269.80,-3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D1" type="right_before_left" x="273.00" y="91.00" incLanes="D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0" shape="276.20,87.80 269.80,87.80 269.80,94.20 273.36,93.49 274.60,92.60 275.49,91.36 276.02,89.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_1_0" dir="r" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" dir="l" state="="/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="="/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_1_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="="/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" dir="l" state="="/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="l" state="M"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" dir="l" state="="/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="M"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_5_0" dir="s" state="="/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="="/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_3_0" dir="l" state="="/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_1_0" dir="l" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="="/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_1_0" dir="l" state="="/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" dir="s" state="="/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="l" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="l" state="="/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
