<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,372.00,248.00" origBoundary="0.00,0.00,372.00,248.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="-1.75,3.50 -1.42,1.20 -0.44,-0.44 1.20,-1.42 3.50,-1.75"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="3.50,1.75 2.73,1.86 2.19,2.19 1.86,2.73 1.75,3.50"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="3.50" shape="-3.50,3.50 0.00,3.50 3.50,3.50 3.50,0.00 3.50,-3.50"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="16.00" length="15.00" width="3.50" shape="-1.75,131.50 -1.75,116.50"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="-1.75,131.50 -1.17,127.45 -0.96,127.10"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="-0.96,127.10 0.56,124.56 3.45,122.83 7.50,122.25"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,125.75 4.98,126.11 3.19,127.19 2.11,128.98 1.75,131.50"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="7.50,125.75 3.45,125.17 0.56,123.44 -1.17,120.55 -1.75,116.50"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,116.50 2.11,119.02 3.19,120.81 4.98,121.89 7.50,122.25"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="16.00" length="15.00" width="3.50" shape="1.75,116.50 1.75,131.50"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.49" width="3.50" shape="-3.50,131.50 0.00,131.50 3.50,131.50 7.50,127.50 7.50,124.00 7.50,120.50 3.50,116.50 0.00,116.50 -3.50,116.50"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="3.50,249.75 1.20,249.42 -0.44,248.44 -1.42,246.80 -1.75,244.50"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1.75,244.50 1.86,245.27 2.19,245.81 2.73,246.14 3.50,246.25"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="3.50" shape="3.50,251.50 3.50,248.00 3.50,244.50 0.00,244.50 -3.50,244.50"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="122.25,7.50 121.89,4.98 120.81,3.19 119.02,2.11 116.50,1.75"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="122.25,7.50 122.83,3.45 124.56,0.56 127.45,-1.17 131.50,-1.75"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="131.50,1.75 128.98,2.11 127.19,3.19 126.11,4.98 125.75,7.50"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="16.00" length="15.00" width="3.50" shape="131.50,1.75 116.50,1.75"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="16.00" length="15.00" width="3.50" shape="116.50,-1.75 131.50,-1.75"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="116.50,-1.75 120.55,-1.17 120.90,-0.96"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="120.90,-0.96 123.44,0.56 125.17,3.45 125.75,7.50"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.49" width="3.50" shape="120.50,7.50 124.00,7.50 127.50,7.50 131.50,3.50 131.50,0.00 131.50,-3.50 116.50,-3.50 116.50,0.00 116.50,3.50"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="122.25,131.50 121.89,128.98 120.81,127.19 119.02,126.11 116.50,125.75"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="16.00" length="15.00" width="3.50" shape="122.25,131.50 122.25,116.50"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="122.25,131.50 123.08,128.22 123.74,127.31"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="123.74,127.31 125.24,125.24 128.22,123.08 131.50,122.25"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="131.50,125.75 128.98,126.11 127.19,127.19 126.11,128.98 125.75,131.50"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="16.00" length="15.00" width="3.50" shape="131.50,125.75 116.50,125.75"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="131.50,125.75 128.22,124.92 125.24,122.76 123.08,119.78 122.25,116.50"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="125.75,116.50 126.11,119.02 127.19,120.81 128.98,121.89 131.50,122.25"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="16.00" length="15.00" width="3.50" shape="125.75,116.50 125.75,131.50"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="125.75,116.50 124.92,119.78 124.26,120.69"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="124.26,120.69 122.76,122.76 119.78,124.92 116.50,125.75"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="116.50,122.25 119.02,121.89 120.81,120.81 121.89,119.02 122.25,116.50"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="16.00" length="15.00" width="3.50" shape="116.50,122.25 131.50,122.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="116.50,122.25 119.78,123.08 122.76,125.24 124.92,128.22 125.75,131.50"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.99" width="3.50" shape="120.50,131.50 124.00,131.50 127.50,131.50 131.50,127.50 131.50,124.00 131.50,120.50 127.50,116.50 124.00,116.50 120.50,116.50 116.50,120.50 116.50,124.00 116.50,127.50"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="16.00" length="15.00" width="3.50" shape="131.50,249.75 116.50,249.75"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="131.50,249.75 127.45,249.17 127.10,248.96"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="127.10,248.96 124.56,247.44 122.83,244.55 122.25,240.50"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="125.75,240.50 126.11,243.02 127.19,244.81 128.98,245.89 131.50,246.25"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="125.75,240.50 125.17,244.55 123.44,247.44 120.55,249.17 116.50,249.75"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="116.50,246.25 119.02,245.89 120.81,244.81 121.89,243.02 122.25,240.50"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="16.00" length="15.00" width="3.50" shape="116.50,246.25 131.50,246.25"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.49" width="3.50" shape="131.50,251.50 131.50,248.00 131.50,244.50 127.50,240.50 124.00,240.50 120.50,240.50 116.50,244.50 116.50,248.00 116.50,251.50"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="246.25,7.50 245.89,4.98 244.81,3.19 243.02,2.11 240.50,1.75"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="246.25,7.50 246.83,3.45 248.56,0.56 251.45,-1.17 255.50,-1.75"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="255.50,1.75 252.98,2.11 251.19,3.19 250.11,4.98 249.75,7.50"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="16.00" length="15.00" width="3.50" shape="255.50,1.75 240.50,1.75"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="16.00" length="15.00" width="3.50" shape="240.50,-1.75 255.50,-1.75"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="240.50,-1.75 244.55,-1.17 244.90,-0.96"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="244.90,-0.96 247.44,0.56 249.17,3.45 249.75,7.50"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.49" width="3.50" shape="244.50,7.50 248.00,7.50 251.50,7.50 255.50,3.50 255.50,0.00 255.50,-3.50 240.50,-3.50 240.50,0.00 240.50,3.50"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="246.25,131.50 245.89,128.98 244.81,127.19 243.02,126.11 240.50,125.75"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="16.00" length="15.00" width="3.50" shape="246.25,131.50 246.25,116.50"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="246.25,131.50 247.08,128.22 247.74,127.31"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="247.74,127.31 249.24,125.24 252.22,123.08 255.50,122.25"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="255.50,125.75 252.98,126.11 251.19,127.19 250.11,128.98 249.75,131.50"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="16.00" length="15.00" width="3.50" shape="255.50,125.75 240.50,125.75"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="255.50,125.75 252.22,124.92 249.24,122.76 247.08,119.78 246.25,116.50"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="249.75,116.50 250.11,119.02 251.19,120.81 252.98,121.89 255.50,122.25"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="16.00" length="15.00" width="3.50" shape="249.75,116.50 249.75,131.50"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="249.75,116.50 248.92,119.78 248.26,120.69"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="248.26,120.69 246.76,122.76 243.78,124.92 240.50,125.75"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="240.50,122.25 243.02,121.89 244.81,120.81 245.89,119.02 246.25,116.50"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="16.00" length="15.00" width="3.50" shape="240.50,122.25 255.50,122.25"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="240.50,122.25 243.78,123.08 246.76,125.24 248.92,128.22 249.75,131.50"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.99" width="3.50" shape="244.50,131.50 248.00,131.50 251.50,131.50 255.50,127.50 255.50,124.00 255.50,120.50 251.50,116.50 248.00,116.50 244.50,116.50 240.50,120.50 240.50,124.00 240.50,127.50"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="16.00" length="15.00" width="3.50" shape="255.50,249.75 240.50,249.75"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="255.50,249.75 251.45,249.17 251.10,248.96"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="251.10,248.96 248.56,247.44 246.83,244.55 246.25,240.50"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="249.75,240.50 250.11,243.02 251.19,244.81 252.98,245.89 255.50,246.25"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="249.75,240.50 249.17,244.55 247.44,247.44 244.55,249.17 240.50,249.75"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="240.50,246.25 243.02,245.89 244.81,244.81 245.89,243.02 246.25,240.50"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="16.00" length="15.00" width="3.50" shape="240.50,246.25 255.50,246.25"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.49" width="3.50" shape="255.50,251.50 255.50,248.00 255.50,244.50 251.50,240.50 248.00,240.50 244.50,240.50 240.50,244.50 240.50,248.00 240.50,251.50"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="370.25,3.50 370.14,2.73 369.81,2.19 369.27,1.86 368.50,1.75"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="6.36" length="8.47" width="3.50" shape="368.50,-1.75 370.80,-1.42 372.44,-0.44 373.42,1.20 373.75,3.50"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="3.50" shape="368.50,3.50 372.00,3.50 375.50,3.50 368.50,-3.50 368.50,0.00 368.50,3.50"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="370.25,131.50 369.89,128.98 368.81,127.19 367.02,126.11 364.50,125.75"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="16.00" length="15.00" width="3.50" shape="370.25,131.50 370.25,116.50"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="16.00" length="15.00" width="3.50" shape="373.75,116.50 373.75,131.50"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="8.22" length="4.50" width="3.50" shape="373.75,116.50 373.17,120.55 372.96,120.90"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="372.96,120.90 371.44,123.44 368.55,125.17 364.50,125.75"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="364.50,122.25 367.02,121.89 368.81,120.81 369.89,119.02 370.25,116.50"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.22" length="14.92" width="3.50" shape="364.50,122.25 368.55,122.83 371.44,124.56 373.17,127.45 373.75,131.50"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.49" width="3.50" shape="368.50,131.50 372.00,131.50 375.50,131.50 375.50,116.50 372.00,116.50 368.50,116.50 364.50,120.50 364.50,124.00 364.50,127.50"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="373.75,244.50 373.42,246.80 372.44,248.44 370.80,249.42 368.50,249.75"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="368.50,246.25 369.27,246.14 369.81,245.81 370.14,245.27 370.25,244.50"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="3.50" shape="375.50,244.50 372.00,244.50 368.50,244.50 368.50,248.00 368.50,251.50"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="16.00" length="113.00" width="3.50" shape="1.75,3.50 1.75,116.50"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="16.00" length="113.00" width="3.50" shape="3.50,-1.75 116.50,-1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="16.00" length="113.00" width="3.50" shape="-1.75,116.50 -1.75,3.50"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="16.00" length="113.00" width="3.50" shape="1.75,131.50 1.75,244.50"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="7.50,122.25 116.50,122.25"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="16.00" length="113.00" width="3.50" shape="-1.75,244.50 -1.75,131.50"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="16.00" length="113.00" width="3.50" shape="3.50,246.25 116.50,246.25"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="16.00" length="113.00" width="3.50" shape="116.50,1.75 3.50,1.75"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="125.75,7.50 125.75,116.50"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="16.00" length="109.00" width="3.50" shape="131.50,-1.75 240.50,-1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="116.50,125.75 7.50,125.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="16.00" length="109.00" width="3.50" shape="122.25,116.50 122.25,7.50"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="16.00" length="109.00" width="3.50" shape="125.75,131.50 125.75,240.50"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="131.50,122.25 240.50,122.25"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="16.00" length="113.00" width="3.50" shape="116.50,249.75 3.50,249.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="122.25,240.50 122.25,131.50"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="16.00" length="109.00" width="3.50" shape="131.50,246.25 240.50,246.25"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="16.00" length="109.00" width="3.50" shape="240.50,1.75 131.50,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="249.75,7.50 249.75,116.50"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="16.00" length="113.00" width="3.50" shape="255.50,-1.75 368.50,-1.75"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="240.50,125.75 131.50,125.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="16.00" length="109.00" width="3.50" shape="246.25,116.50 246.25,7.50"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="16.00" length="109.00" width="3.50" shape="249.75,131.50 249.75,240.50"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="255.50,122.25 364.50,122.25"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="16.00" length="109.00" width="3.50" shape="240.50,249.75 131.50,249.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="246.25,240.50 246.25,131.50"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="16.00" length="113.00" width="3.50" shape="255.50,246.25 368.50,246.25"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="16.00" length="113.00" width="3.50" shape="368.50,1.75 255.50,1.75"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="16.00" length="113.00" width="3.50" shape="373.75,3.50 373.75,116.50"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="16.00" length="109.00" width="3.50" shape="364.50,125.75 255.50,125.75"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="16.00" length="113.00" width="3.50" shape="370.25,116.50 370.25,3.50"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="16.00" length="113.00" width="3.50" shape="373.75,131.50 373.75,244.50"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="16.00" length="113.00" width="3.50" shape="368.50,249.75 255.50,249.75"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="16.00" length="113.00" width="3.50" shape="370.25,244.50 370.25,131.50"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 B0A0_0" intLanes=":A0_0_0 :A0_1_0" shape="-3.50,3.50 3.50,3.50 3.50,-3.50 1.36,-3.31 -0.39,-2.72 -1.75,-1.75 -2.72,-0.39 -3.31,1.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="124.00" incLanes="A2A1_0 B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="-3.50,131.50 3.50,131.50 3.94,129.28 4.50,128.50 5.28,127.94 6.28,127.61 7.50,127.50 7.50,120.50 5.28,120.06 4.50,119.50 3.94,118.72 3.61,117.72 3.50,116.50 -3.50,116.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="248.00" incLanes="B2A2_0 A1A2_0" intLanes=":A2_0_0 :A2_1_0" shape="3.50,251.50 3.50,244.50 -3.50,244.50 -3.31,246.64 -2.72,248.39 -1.75,249.75 -0.39,250.72 1.36,251.31">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="124.00" y="0.00" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_6_0" shape="120.50,7.50 127.50,7.50 127.94,5.28 128.50,4.50 129.28,3.94 130.28,3.61 131.50,3.50 131.50,-3.50 116.50,-3.50 116.50,3.50 118.72,3.94 119.50,4.50 120.06,5.28 120.39,6.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="124.00" y="124.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_13_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="120.50,131.50 127.50,131.50 127.94,129.28 128.50,128.50 129.28,127.94 130.28,127.61 131.50,127.50 131.50,120.50 129.28,120.06 128.50,119.50 127.94,118.72 127.61,117.72 127.50,116.50 120.50,116.50 120.06,118.72 119.50,119.50 118.72,120.06 117.72,120.39 116.50,120.50 116.50,127.50 118.72,127.94 119.50,128.50 120.06,129.28 120.39,130.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="124.00" y="248.00" incLanes="C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="131.50,251.50 131.50,244.50 129.28,244.06 128.50,243.50 127.94,242.72 127.61,241.72 127.50,240.50 120.50,240.50 120.06,242.72 119.50,243.50 118.72,244.06 117.72,244.39 116.50,244.50 116.50,251.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="248.00" y="0.00" incLanes="C1C0_0 D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_6_0" shape="244.50,7.50 251.50,7.50 251.94,5.28 252.50,4.50 253.28,3.94 254.28,3.61 255.50,3.50 255.50,-3.50 240.50,-3.50 240.50,3.50 242.72,3.94 243.50,4.50 244.06,5.28 244.39,6.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="248.00" y="124.00" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_13_0 :C1_9_0 :C1_10_0 :C1_11_0" shape="244.50,131.50 251.50,131.50 251.94,129.28 252.50,128.50 253.28,127.94 254.28,127.61 255.50,127.50 255.50,120.50 253.28,120.06 252.50,119.50 251.94,118.72 251.61,117.72 251.50,116.50 244.50,116.50 244.06,118.72 243.50,119.50 242.72,120.06 241.72,120.39 240.50,120.50 240.50,127.50 242.72,127.94 243.50,128.50 244.06,129.28 244.39,130.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="248.00" y="248.00" incLanes="D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_6_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_5_0" shape="255.50,251.50 255.50,244.50 253.28,244.06 252.50,243.50 251.94,242.72 251.61,241.72 251.50,240.50 244.50,240.50 244.06,242.72 243.50,243.50 242.72,244.06 241.72,244.39 240.50,244.50 240.50,251.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="372.00" y="0.00" incLanes="D1D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0" shape="368.50,3.50 375.50,3.50 375.31,1.36 374.72,-0.39 373.75,-1.75 372.39,-2.72 370.64,-3.31 368.50,-3.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="372.00" y="124.00" incLanes="D2D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_2_0 :D1_6_0 :D1_4_0 :D1_5_0" shape="368.50,131.50 375.50,131.50 375.50,116.50 368.50,116.50 368.06,118.72 367.50,119.50 366.72,120.06 365.72,120.39 364.50,120.50 364.50,127.50 366.72,127.94 367.50,128.50 368.06,129.28 368.39,130.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="372.00" y="248.00" incLanes="D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0" shape="375.50,244.50 368.50,244.50 368.50,251.50 370.64,251.31 372.39,250.72 373.75,249.75 374.72,248.39 375.31,246.64">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="127.10" incLanes=":A1_1_0 A0A1_0" intLanes=":A1_3_0 :A1_4_0 :A1_5_0"/>
    <junction id=":B0_6_0" type="internal" x="120.90" y="-0.96" incLanes=":B0_5_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0"/>
    <junction id=":B1_12_0" type="internal" x="123.74" y="127.31" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="124.26" y="120.69" incLanes=":B1_8_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B2_6_0" type="internal" x="127.10" y="248.96" incLanes=":B2_1_0 A2B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":C0_6_0" type="internal" x="244.90" y="-0.96" incLanes=":C0_5_0 D0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0"/>
    <junction id=":C1_12_0" type="internal" x="247.74" y="127.31" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="248.26" y="120.69" incLanes=":C1_8_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C2_6_0" type="internal" x="251.10" y="248.96" incLanes=":C2_1_0 B2C2_0" intLanes=":C2_3_0 :C2_4_0 :C2_5_0"/>
    <junction id=":D1_6_0" type="internal" x="372.96" y="120.90" incLanes=":D1_3_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_1_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_1_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_8_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_2_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_1_0" dir="l" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_3_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_4_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_5_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_2_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_3_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_5_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="l" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" via=":B0_6_0" dir="l" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" via=":C0_6_0" dir="l" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" via=":C2_6_0" dir="l" state="m"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_3" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_3" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" dir="l" state="m"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>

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
    <connection from=":C0_w0" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
