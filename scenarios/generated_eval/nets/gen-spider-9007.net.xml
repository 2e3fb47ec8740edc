<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="124.00,124.00" convBoundary="0.00,0.00,248.00,248.00" origBoundary="-124.00,-124.00,124.00,124.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.47" length="8.95" width="3.10" shape="116.25,137.30 115.90,134.87 114.86,133.14 113.13,132.10 110.70,131.75"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="14.00" length="26.60" width="3.10" shape="116.25,137.30 116.25,110.70"/>
        <lane id=":A1_1_1" index="1" speed="14.00" length="26.60" width="3.10" shape="119.35,137.30 119.35,110.70"/>
        <lane id=":A1_1_2" index="2" speed="14.00" length="26.60" width="3.10" shape="122.45,137.30 122.45,110.70"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.98" length="22.68" width="3.10" shape="122.45,137.30 123.79,132.03 127.25,127.25 132.03,123.79 137.30,122.45"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.47" length="8.95" width="3.10" shape="137.30,131.75 134.87,132.10 133.14,133.14 132.10,134.87 131.75,137.30"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="14.00" length="26.60" width="3.10" shape="137.30,131.75 110.70,131.75"/>
        <lane id=":A1_6_1" index="1" speed="14.00" length="26.60" width="3.10" shape="137.30,128.65 110.70,128.65"/>
        <lane id=":A1_6_2" index="2" speed="14.00" length="26.60" width="3.10" shape="137.30,125.55 110.70,125.55"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="9.98" length="22.68" width="3.10" shape="137.30,125.55 132.03,124.21 127.25,120.75 123.79,115.97 122.45,110.70"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="6.47" length="8.95" width="3.10" shape="131.75,110.70 132.10,113.13 133.14,114.86 134.87,115.90 137.30,116.25"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="14.00" length="26.60" width="3.10" shape="131.75,110.70 131.75,137.30"/>
        <lane id=":A1_11_1" index="1" speed="14.00" length="26.60" width="3.10" shape="128.65,110.70 128.65,137.30"/>
        <lane id=":A1_11_2" index="2" speed="14.00" length="26.60" width="3.10" shape="125.55,110.70 125.55,137.30"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="9.98" length="22.68" width="3.10" shape="125.55,110.70 124.21,115.97 120.75,120.75 115.97,124.21 110.70,125.55"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="6.47" length="8.95" width="3.10" shape="110.70,116.25 113.13,115.90 114.86,114.86 115.90,113.13 116.25,110.70"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="14.00" length="26.60" width="3.10" shape="110.70,116.25 137.30,116.25"/>
        <lane id=":A1_16_1" index="1" speed="14.00" length="26.60" width="3.10" shape="110.70,119.35 137.30,119.35"/>
        <lane id=":A1_16_2" index="2" speed="14.00" length="26.60" width="3.10" shape="110.70,122.45 137.30,122.45"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.98" length="22.68" width="3.10" shape="110.70,122.45 115.97,123.79 120.75,127.25 124.21,132.03 125.55,137.30"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="14.00" length="26.98" width="3.10" shape="193.85,131.75 190.79,132.78 186.26,135.86 180.26,140.99 172.78,148.18"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="14.00" length="34.30" width="3.10" shape="193.85,131.75 159.55,131.75"/>
        <lane id=":B1_1_1" index="1" speed="14.00" length="34.30" width="3.10" shape="193.85,128.65 159.55,128.65"/>
        <lane id=":B1_1_2" index="2" speed="14.00" length="34.30" width="3.10" shape="193.85,125.55 159.55,125.55"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="14.00" length="2.85" width="3.10" shape="193.85,125.55 191.08,124.87"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="14.00" length="31.30" width="3.10" shape="191.08,124.87 188.94,124.35 182.69,120.76 175.11,114.77 166.20,106.39"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="14.00" length="26.98" width="3.10" shape="172.78,99.82 180.26,107.01 186.26,112.14 190.79,115.22 193.85,116.25"/>
        <lane id=":B1_5_1" index="1" speed="14.00" length="29.37" width="3.10" shape="170.58,102.01 178.54,109.59 185.07,115.01 190.18,118.27 193.85,119.35"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="14.00" length="50.16" width="3.10" shape="170.58,102.01 178.83,113.00 181.58,124.00 178.83,135.00 170.58,145.99"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.19" length="12.87" width="3.10" shape="168.39,104.20 172.65,111.37 172.35,115.89"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.19" length="17.65" width="3.10" shape="172.35,115.89 172.19,118.28 167.62,123.49 159.55,125.55"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="5.43" length="9.59" width="3.10" shape="159.55,116.25 162.59,115.91 163.99,114.88 163.73,113.17 161.82,110.78"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="14.00" length="34.30" width="3.10" shape="159.55,116.25 193.85,116.25"/>
        <lane id=":B1_10_1" index="1" speed="14.00" length="34.30" width="3.10" shape="159.55,119.35 193.85,119.35"/>
        <lane id=":B1_10_2" index="2" speed="14.00" length="34.30" width="3.10" shape="159.55,122.45 193.85,122.45"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="9.19" length="2.74" width="3.10" shape="159.55,122.45 162.21,123.13"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="9.19" length="27.78" width="3.10" shape="162.21,123.13 167.62,124.51 172.19,129.72 172.65,136.63 168.39,143.80"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="5.43" length="9.59" width="3.10" shape="161.82,137.22 163.73,134.83 163.99,133.12 162.59,132.09 159.55,131.75"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="12.33" length="35.16" width="3.10" shape="164.01,139.42 169.79,131.71 171.72,124.00 169.79,116.29 164.01,108.58"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="14.00" length="19.35" width="3.10" shape="164.01,139.42 173.40,130.64 178.53,126.66"/>
        <lane id=":B1_16_1" index="1" speed="14.00" length="15.06" width="3.10" shape="166.20,141.61 175.11,133.23 177.33,131.47"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="14.00" length="17.21" width="3.10" shape="178.53,126.66 181.50,124.37 188.32,120.60 193.85,119.35"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="14.00" length="19.10" width="3.10" shape="177.33,131.47 182.69,127.24 188.94,123.65 193.85,122.45"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="14.00" length="28.15" width="3.10" shape="116.25,193.85 115.01,186.25 111.58,181.85 106.37,178.18 99.82,172.78"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="14.00" length="34.30" width="3.10" shape="116.25,193.85 116.25,159.55"/>
        <lane id=":B2_1_1" index="1" speed="14.00" length="34.30" width="3.10" shape="119.35,193.85 119.35,159.55"/>
        <lane id=":B2_1_2" index="2" speed="14.00" length="34.30" width="3.10" shape="122.45,193.85 122.45,159.55"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="14.00" length="2.85" width="3.10" shape="122.45,193.85 123.13,191.08"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="14.00" length="31.30" width="3.10" shape="123.13,191.08 123.65,188.94 127.24,182.69 133.23,175.11 141.61,166.20"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="14.00" length="26.98" width="3.10" shape="148.18,172.78 140.99,180.26 135.86,186.26 132.78,190.79 131.75,193.85"/>
        <lane id=":B2_5_1" index="1" speed="14.00" length="29.37" width="3.10" shape="145.99,170.58 138.41,178.54 132.99,185.07 129.73,190.18 128.65,193.85"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="14.00" length="50.16" width="3.10" shape="145.99,170.58 135.00,178.83 124.00,181.58 113.00,178.83 102.01,170.58"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.19" length="12.87" width="3.10" shape="143.80,168.39 136.63,172.65 132.11,172.35"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.19" length="17.65" width="3.10" shape="132.11,172.35 129.72,172.19 124.51,167.62 122.45,159.55"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="5.43" length="9.59" width="3.10" shape="131.75,159.55 132.09,162.59 133.12,163.99 134.83,163.73 137.22,161.82"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="14.00" length="34.30" width="3.10" shape="131.75,159.55 131.75,193.85"/>
        <lane id=":B2_10_1" index="1" speed="14.00" length="34.30" width="3.10" shape="128.65,159.55 128.65,193.85"/>
        <lane id=":B2_10_2" index="2" speed="14.00" length="34.30" width="3.10" shape="125.55,159.55 125.55,193.85"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="9.19" length="2.74" width="3.10" shape="125.55,159.55 124.87,162.21"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="9.19" length="27.78" width="3.10" shape="124.87,162.21 123.49,167.62 118.28,172.19 111.37,172.65 104.20,168.39"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="5.43" length="9.59" width="3.10" shape="110.78,161.82 113.17,163.73 114.88,163.99 115.91,162.59 116.25,159.55"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="12.33" length="35.16" width="3.10" shape="108.58,164.01 116.29,169.79 124.00,171.72 131.71,169.79 139.42,164.01"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="14.00" length="19.35" width="3.10" shape="108.58,164.01 117.36,173.40 121.34,178.53"/>
        <lane id=":B2_16_1" index="1" speed="14.00" length="17.75" width="3.10" shape="106.39,166.20 113.86,172.89 119.60,178.06"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="14.00" length="17.21" width="3.10" shape="121.34,178.53 123.63,181.50 127.40,188.32 128.65,193.85"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="14.00" length="17.28" width="3.10" shape="119.60,178.06 119.95,178.38 124.05,184.69 125.55,193.85"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="14.00" length="26.98" width="3.10" shape="75.22,148.18 67.74,140.99 61.74,135.86 57.21,132.78 54.15,131.75"/>
        <lane id=":B3_0_1" index="1" speed="14.00" length="29.37" width="3.10" shape="77.42,145.99 69.46,138.41 62.93,132.99 57.82,129.73 54.15,128.65"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="14.00" length="50.16" width="3.10" shape="77.42,145.99 69.17,135.00 66.42,124.00 69.17,113.00 77.42,102.01"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.19" length="12.87" width="3.10" shape="79.61,143.80 75.35,136.63 75.65,132.11"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.19" length="17.65" width="3.10" shape="75.65,132.11 75.81,129.72 80.38,124.51 88.45,122.45"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.43" length="9.59" width="3.10" shape="88.45,131.75 85.41,132.09 84.01,133.12 84.27,134.83 86.18,137.22"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="14.00" length="34.30" width="3.10" shape="88.45,131.75 54.15,131.75"/>
        <lane id=":B3_5_1" index="1" speed="14.00" length="34.30" width="3.10" shape="88.45,128.65 54.15,128.65"/>
        <lane id=":B3_5_2" index="2" speed="14.00" length="34.30" width="3.10" shape="88.45,125.55 54.15,125.55"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.19" length="2.74" width="3.10" shape="88.45,125.55 85.79,124.87"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.19" length="27.78" width="3.10" shape="85.79,124.87 80.38,123.49 75.81,118.28 75.35,111.37 79.61,104.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="5.43" length="9.59" width="3.10" shape="86.18,110.78 84.27,113.17 84.01,114.88 85.41,115.91 88.45,116.25"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="12.33" length="35.16" width="3.10" shape="83.99,108.58 78.21,116.29 76.28,124.00 78.21,131.71 83.99,139.42"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="14.00" length="19.35" width="3.10" shape="83.99,108.58 74.60,117.36 69.47,121.34"/>
        <lane id=":B3_11_1" index="1" speed="14.00" length="15.06" width="3.10" shape="81.80,106.39 72.89,114.77 70.67,116.53"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" speed="14.00" length="17.21" width="3.10" shape="69.47,121.34 66.50,123.63 59.68,127.40 54.15,128.65"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="14.00" length="19.10" width="3.10" shape="70.67,116.53 65.31,120.76 59.06,124.35 54.15,125.55"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="14.00" length="26.98" width="3.10" shape="54.15,116.25 57.21,115.22 61.74,112.14 67.74,107.01 75.22,99.82"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="14.00" length="34.30" width="3.10" shape="54.15,116.25 88.45,116.25"/>
        <lane id=":B3_14_1" index="1" speed="14.00" length="34.30" width="3.10" shape="54.15,119.35 88.45,119.35"/>
        <lane id=":B3_14_2" index="2" speed="14.00" length="34.30" width="3.10" shape="54.15,122.45 88.45,122.45"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="14.00" length="2.85" width="3.10" shape="54.15,122.45 56.92,123.13"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" speed="14.00" length="31.30" width="3.10" shape="56.92,123.13 59.06,123.65 65.31,127.24 72.89,133.23 81.80,141.61"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.43" length="9.59" width="3.10" shape="116.25,88.45 115.91,85.41 114.88,84.01 113.17,84.27 110.78,86.18"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="14.00" length="34.30" width="3.10" shape="116.25,88.45 116.25,54.15"/>
        <lane id=":B4_1_1" index="1" speed="14.00" length="34.30" width="3.10" shape="119.35,88.45 119.35,54.15"/>
        <lane id=":B4_1_2" index="2" speed="14.00" length="34.30" width="3.10" shape="122.45,88.45 122.45,54.15"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="9.19" length="2.74" width="3.10" shape="122.45,88.45 123.13,85.79"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.19" length="27.78" width="3.10" shape="123.13,85.79 124.51,80.38 129.72,75.81 136.63,75.35 143.80,79.61"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="5.43" length="9.59" width="3.10" shape="137.22,86.18 134.83,84.27 133.12,84.01 132.09,85.41 131.75,88.45"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="12.33" length="35.16" width="3.10" shape="139.42,83.99 131.71,78.21 124.00,76.28 116.29,78.21 108.58,83.99"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="14.00" length="33.00" width="3.10" shape="139.42,83.99 131.81,76.96 125.41,70.72 120.99,63.65 120.08,58.36"/>
        <lane id=":B4_7_1" index="1" speed="14.00" length="35.03" width="3.10" shape="141.61,81.80 134.14,75.11 128.05,69.62 123.95,63.31 122.45,54.15"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="14.00" length="4.27" width="3.10" shape="120.08,58.36 119.35,54.15"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="14.00" length="28.15" width="3.10" shape="131.75,54.15 132.99,61.75 136.42,66.15 141.63,69.82 148.18,75.22"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="14.00" length="34.30" width="3.10" shape="131.75,54.15 131.75,88.45"/>
        <lane id=":B4_10_1" index="1" speed="14.00" length="34.30" width="3.10" shape="128.65,54.15 128.65,88.45"/>
        <lane id=":B4_10_2" index="2" speed="14.00" length="34.30" width="3.10" shape="125.55,54.15 125.55,88.45"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="14.00" length="2.85" width="3.10" shape="125.55,54.15 124.87,56.92"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" speed="14.00" length="31.30" width="3.10" shape="124.87,56.92 124.35,59.06 120.76,65.31 114.77,72.89 106.39,81.80"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="14.00" length="26.98" width="3.10" shape="99.82,75.22 107.01,67.74 112.14,61.74 115.22,57.21 116.25,54.15"/>
        <lane id=":B4_14_1" index="1" speed="14.00" length="29.37" width="3.10" shape="102.01,77.42 109.59,69.46 115.01,62.93 118.27,57.82 119.35,54.15"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="14.00" length="50.16" width="3.10" shape="102.01,77.42 113.00,69.17 124.00,66.42 135.00,69.17 145.99,77.42"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="9.19" length="12.87" width="3.10" shape="104.20,79.61 111.37,75.35 115.89,75.65"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" speed="9.19" length="17.65" width="3.10" shape="115.89,75.65 118.28,75.81 123.49,80.38 125.55,88.45"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="14.00" length="55.16" width="3.10" shape="234.78,99.82 243.84,111.91 246.87,124.00 243.84,136.09 234.78,148.18"/>
        <lane id=":C1_0_1" index="1" speed="14.00" length="50.16" width="3.10" shape="232.58,102.01 240.83,113.00 243.58,124.00 240.83,135.00 232.58,145.99"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="9.72" length="6.51" width="3.10" shape="230.39,104.20 233.78,109.76"/>
        <lane id=":C1_2_1" index="1" speed="9.19" length="5.80" width="3.10" shape="230.39,104.20 233.35,109.19"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="9.72" length="27.83" width="3.10" shape="233.78,109.76 235.35,112.33 235.22,120.26 230.46,126.27 221.55,128.65"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.19" length="24.72" width="3.10" shape="233.35,109.19 234.65,111.37 234.19,118.28 229.62,123.49 221.55,125.55"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="5.43" length="9.59" width="3.10" shape="221.55,116.25 224.59,115.91 225.99,114.88 225.73,113.17 223.82,110.78"/>
        <lane id=":C1_4_1" index="1" speed="7.33" length="18.86" width="3.10" shape="221.55,119.35 227.54,118.68 230.28,116.66 229.77,113.29 226.01,108.58"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="9.72" length="34.34" width="3.10" shape="221.55,122.45 230.80,124.69 236.31,130.39 237.20,138.00 232.58,145.99"/>
        <lane id=":C1_6_1" index="1" speed="9.19" length="30.52" width="3.10" shape="221.55,122.45 229.62,124.51 234.19,129.72 234.65,136.63 230.39,143.80"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="5.43" length="9.59" width="3.10" shape="223.82,137.22 225.73,134.83 225.99,133.12 224.59,132.09 221.55,131.75"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="11.45" length="30.16" width="3.10" shape="223.82,137.22 228.77,130.61 230.43,124.00 228.77,117.39 223.82,110.78"/>
        <lane id=":C1_9_1" index="1" speed="12.33" length="35.16" width="3.10" shape="226.01,139.42 231.79,131.71 233.72,124.00 231.79,116.29 226.01,108.58"/>
        <lane id=":C1_9_2" index="2" speed="13.15" length="40.16" width="3.10" shape="228.20,141.61 234.80,132.80 237.00,124.00 234.80,115.20 228.20,106.39"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="14.00" length="55.16" width="3.10" shape="148.18,234.78 136.09,243.84 124.00,246.87 111.91,243.84 99.82,234.78"/>
        <lane id=":C2_0_1" index="1" speed="14.00" length="50.16" width="3.10" shape="145.99,232.58 135.00,240.83 124.00,243.58 113.00,240.83 102.01,232.58"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="9.72" length="6.51" width="3.10" shape="143.80,230.39 138.24,233.78"/>
        <lane id=":C2_2_1" index="1" speed="9.19" length="5.80" width="3.10" shape="143.80,230.39 138.81,233.35"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="9.72" length="27.83" width="3.10" shape="138.24,233.78 135.67,235.35 127.74,235.22 121.73,230.46 119.35,221.55"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.19" length="24.72" width="3.10" shape="138.81,233.35 136.63,234.65 129.72,234.19 124.51,229.62 122.45,221.55"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="5.43" length="9.59" width="3.10" shape="131.75,221.55 132.09,224.59 133.12,225.99 134.83,225.73 137.22,223.82"/>
        <lane id=":C2_4_1" index="1" speed="7.33" length="18.86" width="3.10" shape="128.65,221.55 129.32,227.54 131.34,230.28 134.71,229.77 139.42,226.01"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="9.72" length="34.34" width="3.10" shape="125.55,221.55 123.31,230.80 117.61,236.31 110.00,237.20 102.01,232.58"/>
        <lane id=":C2_6_1" index="1" speed="9.19" length="30.52" width="3.10" shape="125.55,221.55 123.49,229.62 118.28,234.19 111.37,234.65 104.20,230.39"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="5.43" length="9.59" width="3.10" shape="110.78,223.82 113.17,225.73 114.88,225.99 115.91,224.59 116.25,221.55"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="11.45" length="30.16" width="3.10" shape="110.78,223.82 117.39,228.77 124.00,230.43 130.61,228.77 137.22,223.82"/>
        <lane id=":C2_9_1" index="1" speed="12.33" length="35.16" width="3.10" shape="108.58,226.01 116.29,231.79 124.00,233.72 131.71,231.79 139.42,226.01"/>
        <lane id=":C2_9_2" index="2" speed="13.15" length="40.16" width="3.10" shape="106.39,228.20 115.20,234.80 124.00,237.00 132.80,234.80 141.61,228.20"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="14.00" length="55.16" width="3.10" shape="13.22,148.18 4.16,136.09 1.13,124.00 4.16,111.91 13.22,99.82"/>
        <lane id=":C3_0_1" index="1" speed="14.00" length="50.16" width="3.10" shape="15.42,145.99 7.17,135.00 4.42,124.00 7.17,113.00 15.42,102.01"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="9.72" length="6.51" width="3.10" shape="17.61,143.80 14.22,138.24"/>
        <lane id=":C3_2_1" index="1" speed="9.19" length="5.80" width="3.10" shape="17.61,143.80 14.65,138.81"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="9.72" length="27.83" width="3.10" shape="14.22,138.24 12.65,135.67 12.78,127.74 17.54,121.73 26.45,119.35"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="9.19" length="24.72" width="3.10" shape="14.65,138.81 13.35,136.63 13.81,129.72 18.38,124.51 26.45,122.45"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.43" length="9.59" width="3.10" shape="26.45,131.75 23.41,132.09 22.01,133.12 22.27,134.83 24.18,137.22"/>
        <lane id=":C3_4_1" index="1" speed="7.33" length="18.86" width="3.10" shape="26.45,128.65 20.46,129.32 17.72,131.34 18.23,134.71 21.99,139.42"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="9.72" length="34.34" width="3.10" shape="26.45,125.55 17.20,123.31 11.69,117.61 10.80,110.00 15.42,102.01"/>
        <lane id=":C3_6_1" index="1" speed="9.19" length="30.52" width="3.10" shape="26.45,125.55 18.38,123.49 13.81,118.28 13.35,111.37 17.61,104.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="5.43" length="9.59" width="3.10" shape="24.18,110.78 22.27,113.17 22.01,114.88 23.41,115.91 26.45,116.25"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="11.45" length="30.16" width="3.10" shape="24.18,110.78 19.23,117.39 17.57,124.00 19.23,130.61 24.18,137.22"/>
        <lane id=":C3_9_1" index="1" speed="12.33" length="35.16" width="3.10" shape="21.99,108.58 16.21,116.29 14.28,124.00 16.21,131.71 21.99,139.42"/>
        <lane id=":C3_9_2" index="2" speed="13.15" length="40.16" width="3.10" shape="19.80,106.39 13.20,115.20 11.00,124.00 13.20,132.80 19.80,141.61"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="5.43" length="9.59" width="3.10" shape="116.25,26.45 115.91,23.41 114.88,22.01 113.17,22.27 110.78,24.18"/>
        <lane id=":C4_0_1" index="1" speed="7.33" length="18.86" width="3.10" shape="119.35,26.45 118.68,20.46 116.66,17.72 113.29,18.23 108.58,21.99"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="9.72" length="34.34" width="3.10" shape="122.45,26.45 124.69,17.20 130.39,11.69 138.00,10.80 145.99,15.42"/>
        <lane id=":C4_2_1" index="1" speed="9.19" length="30.52" width="3.10" shape="122.45,26.45 124.51,18.38 129.72,13.81 136.63,13.35 143.80,17.61"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.43" length="9.59" width="3.10" shape="137.22,24.18 134.83,22.27 133.12,22.01 132.09,23.41 131.75,26.45"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="11.45" length="30.16" width="3.10" shape="137.22,24.18 130.61,19.23 124.00,17.57 117.39,19.23 110.78,24.18"/>
        <lane id=":C4_5_1" index="1" speed="12.33" length="35.16" width="3.10" shape="139.42,21.99 131.71,16.21 124.00,14.28 116.29,16.21 108.58,21.99"/>
        <lane id=":C4_5_2" index="2" speed="13.15" length="40.16" width="3.10" shape="141.61,19.80 132.80,13.20 124.00,11.00 115.20,13.20 106.39,19.80"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="14.00" length="55.16" width="3.10" shape="99.82,13.22 111.91,4.16 124.00,1.13 136.09,4.16 148.18,13.22"/>
        <lane id=":C4_8_1" index="1" speed="14.00" length="50.16" width="3.10" shape="102.01,15.42 113.00,7.17 124.00,4.42 135.00,7.17 145.99,15.42"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="9.72" length="6.51" width="3.10" shape="104.20,17.61 109.76,14.22"/>
        <lane id=":C4_10_1" index="1" speed="9.19" length="5.80" width="3.10" shape="104.20,17.61 109.19,14.65"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="9.72" length="27.83" width="3.10" shape="109.76,14.22 112.33,12.65 120.26,12.78 126.27,17.54 128.65,26.45"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="9.19" length="24.72" width="3.10" shape="109.19,14.65 111.37,13.35 118.28,13.81 123.49,18.38 125.55,26.45"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="14.00" length="22.25" width="3.10" shape="137.30,116.25 159.55,116.25"/>
        <lane id="A1B1_1" index="1" speed="14.00" length="22.25" width="3.10" shape="137.30,119.35 159.55,119.35"/>
        <lane id="A1B1_2" index="2" speed="14.00" length="22.25" width="3.10" shape="137.30,122.45 159.55,122.45"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="14.00" length="22.25" width="3.10" shape="131.75,137.30 131.75,159.55"/>
        <lane id="A1B2_1" index="1" speed="14.00" length="22.25" width="3.10" shape="128.65,137.30 128.65,159.55"/>
        <lane id="A1B2_2" index="2" speed="14.00" length="22.25" width="3.10" shape="125.55,137.30 125.55,159.55"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="14.00" length="22.25" width="3.10" shape="110.70,131.75 88.45,131.75"/>
        <lane id="A1B3_1" index="1" speed="14.00" length="22.25" width="3.10" shape="110.70,128.65 88.45,128.65"/>
        <lane id="A1B3_2" index="2" speed="14.00" length="22.25" width="3.10" shape="110.70,125.55 88.45,125.55"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="14.00" length="22.25" width="3.10" shape="116.25,110.70 116.25,88.45"/>
        <lane id="A1B4_1" index="1" speed="14.00" length="22.25" width="3.10" shape="119.35,110.70 119.35,88.45"/>
        <lane id="A1B4_2" index="2" speed="14.00" length="22.25" width="3.10" shape="122.45,110.70 122.45,88.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="14.00" length="22.25" width="3.10" shape="159.55,131.75 137.30,131.75"/>
        <lane id="B1A1_1" index="1" speed="14.00" length="22.25" width="3.10" shape="159.55,128.65 137.30,128.65"/>
        <lane id="B1A1_2" index="2" speed="14.00" length="22.25" width="3.10" shape="159.55,125.55 137.30,125.55"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="14.00" length="34.78" width="3.10" shape="172.78,148.18 148.18,172.78"/>
        <lane id="B1B2_1" index="1" speed="14.00" length="34.78" width="3.10" shape="170.58,145.99 145.99,170.58"/>
        <lane id="B1B2_2" index="2" speed="14.00" length="34.78" width="3.10" shape="168.39,143.80 143.80,168.39"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="14.00" length="34.78" width="3.10" shape="161.82,110.78 137.22,86.18"/>
        <lane id="B1B4_1" index="1" speed="14.00" length="34.78" width="3.10" shape="164.01,108.58 139.42,83.99"/>
        <lane id="B1B4_2" index="2" speed="14.00" length="34.78" width="3.10" shape="166.20,106.39 141.61,81.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="14.00" length="27.70" width="3.10" shape="193.85,116.25 221.55,116.25"/>
        <lane id="B1C1_1" index="1" speed="14.00" length="27.70" width="3.10" shape="193.85,119.35 221.55,119.35"/>
        <lane id="B1C1_2" index="2" speed="14.00" length="27.70" width="3.10" shape="193.85,122.45 221.55,122.45"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="14.00" length="22.25" width="3.10" shape="116.25,159.55 116.25,137.30"/>
        <lane id="B2A1_1" index="1" speed="14.00" length="22.25" width="3.10" shape="119.35,159.55 119.35,137.30"/>
        <lane id="B2A1_2" index="2" speed="14.00" length="22.25" width="3.10" shape="122.45,159.55 122.45,137.30"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="14.00" length="34.78" width="3.10" shape="137.22,161.82 161.82,137.22"/>
        <lane id="B2B1_1" index="1" speed="14.00" length="34.78" width="3.10" shape="139.42,164.01 164.01,139.42"/>
        <lane id="B2B1_2" index="2" speed="14.00" length="34.78" width="3.10" shape="141.61,166.20 166.20,141.61"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="14.00" length="34.78" width="3.10" shape="99.82,172.78 75.22,148.18"/>
        <lane id="B2B3_1" index="1" speed="14.00" length="34.78" width="3.10" shape="102.01,170.58 77.42,145.99"/>
        <lane id="B2B3_2" index="2" speed="14.00" length="34.78" width="3.10" shape="104.20,168.39 79.61,143.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="14.00" length="27.70" width="3.10" shape="131.75,193.85 131.75,221.55"/>
        <lane id="B2C2_1" index="1" speed="14.00" length="27.70" width="3.10" shape="128.65,193.85 128.65,221.55"/>
        <lane id="B2C2_2" index="2" speed="14.00" length="27.70" width="3.10" shape="125.55,193.85 125.55,221.55"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="14.00" length="22.25" width="3.10" shape="88.45,116.25 110.70,116.25"/>
        <lane id="B3A1_1" index="1" speed="14.00" length="22.25" width="3.10" shape="88.45,119.35 110.70,119.35"/>
        <lane id="B3A1_2" index="2" speed="14.00" length="22.25" width="3.10" shape="88.45,122.45 110.70,122.45"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="14.00" length="34.78" width="3.10" shape="86.18,137.22 110.78,161.82"/>
        <lane id="B3B2_1" index="1" speed="14.00" length="34.78" width="3.10" shape="83.99,139.42 108.58,164.01"/>
        <lane id="B3B2_2" index="2" speed="14.00" length="34.78" width="3.10" shape="81.80,141.61 106.39,166.20"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="14.00" length="34.78" width="3.10" shape="75.22,99.82 99.82,75.22"/>
        <lane id="B3B4_1" index="1" speed="14.00" length="34.78" width="3.10" shape="77.42,102.01 102.01,77.42"/>
        <lane id="B3B4_2" index="2" speed="14.00" length="34.78" width="3.10" shape="79.61,104.20 104.20,79.61"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="14.00" length="27.70" width="3.10" shape="54.15,131.75 26.45,131.75"/>
        <lane id="B3C3_1" index="1" speed="14.00" length="27.70" width="3.10" shape="54.15,128.65 26.45,128.65"/>
        <lane id="B3C3_2" index="2" speed="14.00" length="27.70" width="3.10" shape="54.15,125.55 26.45,125.55"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="14.00" length="22.25" width="3.10" shape="131.75,88.45 131.75,110.70"/>
        <lane id="B4A1_1" index="1" speed="14.00" length="22.25" width="3.10" shape="128.65,88.45 128.65,110.70"/>
        <lane id="B4A1_2" index="2" speed="14.00" length="22.25" width="3.10" shape="125.55,88.45 125.55,110.70"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="14.00" length="34.78" width="3.10" shape="148.18,75.22 172.78,99.82"/>
        <lane id="B4B1_1" index="1" speed="14.00" length="34.78" width="3.10" shape="145.99,77.42 170.58,102.01"/>
        <lane id="B4B1_2" index="2" speed="14.00" length="34.78" width="3.10" shape="143.80,79.61 168.39,104.20"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="14.00" length="34.78" width="3.10" shape="110.78,86.18 86.18,110.78"/>
        <lane id="B4B3_1" index="1" speed="14.00" length="34.78" width="3.10" shape="108.58,83.99 83.99,108.58"/>
        <lane id="B4B3_2" index="2" speed="14.00" length="34.78" width="3.10" shape="106.39,81.80 81.80,106.39"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="14.00" length="27.70" width="3.10" shape="116.25,54.15 116.25,26.45"/>
        <lane id="B4C4_1" index="1" speed="14.00" length="27.70" width="3.10" shape="119.35,54.15 119.35,26.45"/>
        <lane id="B4C4_2" index="2" speed="14.00" length="27.70" width="3.10" shape="122.45,54.15 122.45,26.45"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="14.00" length="27.70" width="3.10" shape="221.55,131.75 193.85,131.75"/>
        <lane id="C1B1_1" index="1" speed="14.00" length="27.70" width="3.10" shape="221.55,128.65 193.85,128.65"/>
        <lane id="C1B1_2" index="2" speed="14.00" length="27.70" width="3.10" shape="221.55,125.55 193.85,125.55"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="14.00" length="122.46" width="3.10" shape="234.78,148.18 148.18,234.78"/>
        <lane id="C1C2_1" index="1" speed="14.00" length="122.46" width="3.10" shape="232.58,145.99 145.99,232.58"/>
        <lane id="C1C2_2" index="2" speed="14.00" length="122.46" width="3.10" shape="230.39,143.80 143.80,230.39"/>
    </edge>
    <edge id="C1C4" from="C1" to="C4" priority="-1">
        <lane id="C1C4_0" index="0" speed="14.00" length="122.46" width="3.10" shape="223.82,110.78 137.22,24.18"/>
        <lane id="C1C4_1" index="1" speed="14.00" length="122.46" width="3.10" shape="226.01,108.58 139.42,21.99"/>
        <lane id="C1C4_2" index="2" speed="14.00" length="122.46" width="3.10" shape="228.20,106.39 141.61,19.80"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="14.00" length="27.70" width="3.10" shape="116.25,221.55 116.25,193.85"/>
        <lane id="C2B2_1" index="1" speed="14.00" length="27.70" width="3.10" shape="119.35,221.55 119.35,193.85"/>
        <lane id="C2B2_2" index="2" speed="14.00" length="27.70" width="3.10" shape="122.45,221.55 122.45,193.85"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="14.00" length="122.46" width="3.10" shape="137.22,223.82 223.82,137.22"/>
        <lane id="C2C1_1" index="1" speed="14.00" length="122.46" width="3.10" shape="139.42,226.01 226.01,139.42"/>
        <lane id="C2C1_2" index="2" speed="14.00" length="122.46" width="3.10" shape="141.61,228.20 228.20,141.61"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="14.00" length="122.46" width="3.10" shape="99.82,234.78 13.22,148.18"/>
        <lane id="C2C3_1" index="1" speed="14.00" length="122.46" width="3.10" shape="102.01,232.58 15.42,145.99"/>
        <lane id="C2C3_2" index="2" speed="14.00" length="122.46" width="3.10" shape="104.20,230.39 17.61,143.80"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="14.00" length="27.70" width="3.10" shape="26.45,116.25 54.15,116.25"/>
        <lane id="C3B3_1" index="1" speed="14.00" length="27.70" width="3.10" shape="26.45,119.35 54.15,119.35"/>
        <lane id="C3B3_2" index="2" speed="14.00" length="27.70" width="3.10" shape="26.45,122.45 54.15,122.45"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="14.00" length="122.46" width="3.10" shape="24.18,137.22 110.78,223.82"/>
        <lane id="C3C2_1" index="1" speed="14.00" length="122.46" width="3.10" shape="21.99,139.42 108.58,226.01"/>
        <lane id="C3C2_2" index="2" speed="14.00" length="122.46" width="3.10" shape="19.80,141.61 106.39,228.20"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="14.00" length="122.46" width="3.10" shape="13.22,99.82 99.82,13.22"/>
        <lane id="C3C4_1" index="1" speed="14.00" length="122.46" width="3.10" shape="15.42,102.01 102.01,15.42"/>
        <lane id="C3C4_2" index="2" speed="14.00" length="122.46" width="3.10" shape="17.61,104.20 104.20,17.61"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="14.00" length="27.70" width="3.10" shape="131.75,26.45 131.75,54.15"/>
        <lane id="C4B4_1" index="1" speed="14.00" length="27.70" width="3.10" shape="128.65,26.45 128.65,54.15"/>
        <lane id="C4B4_2" index="2" speed="14.00" length="27.70" width="3.10" shape="125.55,26.45 125.55,54.15"/>
    </edge>
    <edge id="C4C1" from="C4" to="C1" priority="-1">
        <lane id="C4C1_0" index="0" speed="14.00" length="122.46" width="3.10" shape="148.18,13.22 234.78,99.82"/>
        <lane id="C4C1_1" index="1" speed="14.00" length="122.46" width="3.10" shape="145.99,15.42 232.58,102.01"/>
        <lane id="C4C1_2" index="2" speed="14.00" length="122.46" width="3.10" shape="143.80,17.61 230.39,104.20"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="14.00" length="122.46" width="3.10" shape="110.78,24.18 24.18,110.78"/>
        <lane id="C4C3_1" index="1" speed="14.00" length="122.46" width="3.10" shape="108.58,21.99 21.99,108.58"/>
        <lane id="C4C3_2" index="2" speed="14.00" length="122.46" width="3.10" shape="106.39,19.80 19.80,106.39"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGGGgrrrrGGGGgrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="GrrrrGGGgGrrrrGGgg"/>
        <phase duration="3"  state="yrrrryyygyrrrryygg"/>
        <phase duration="6"  state="rrrrrrrrGrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryrrrrrrryy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="GGGGgrrrrGGGGgrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="GrrrrGGGgGrrrrGGgg"/>
        <phase duration="3"  state="yrrrryyygyrrrryygg"/>
        <phase duration="6"  state="rrrrrrrrGrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryrrrrrrryy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrGGGGgrrrrGGGGg"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="GGGgGrrrrGGggGrrrr"/>
        <phase duration="3"  state="yyygyrrrryyggyrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="37" state="GGGGgrrrrGGGGgrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="GrrrrGGggGrrrrGGGg"/>
        <phase duration="3"  state="yrrrryyggyrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryyrrrrrrrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGggrrrrGGGG"/>
        <phase duration="3"  state="yyggrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrryyyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="37" state="GGggrrrrGGGG"/>
        <phase duration="3"  state="yyggrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrryyyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="GGggrrrrGGGG"/>
        <phase duration="3"  state="yyggrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrryyyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrGGGGGGgg"/>
        <phase duration="3"  state="rrrryyyyyygg"/>
        <phase duration="6"  state="rrrrrrrrGGGG"/>
        <phase duration="3"  state="rrrrrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="36" state="GGGGGrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A1" type="unregulated" x="124.00" y="124.00" incLanes="B2A1_0 B2A1_1 B2A1_2 B1A1_0 B1A1_1 B1A1_2 B4A1_0 B4A1_1 B4A1_2 B3A1_0 B3A1_1 B3A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_1_2 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_6_2 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_11_2 :A1_14_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_16_2 :A1_19_0" shape="114.70,137.30 133.30,137.30 133.74,135.08 134.30,134.30 135.08,133.74 136.08,133.41 137.30,133.30 137.30,114.70 135.08,114.26 134.30,113.70 133.74,112.92 133.41,111.92 133.30,110.70 114.70,110.70 114.26,112.92 113.70,113.70 112.92,114.26 111.92,114.59 110.70,114.70 110.70,133.30 112.92,133.74 113.70,134.30 114.26,135.08 114.59,136.08"/>
    <junction id="B1" type="traffic_light" x="186.00" y="124.00" incLanes="C1B1_0 C1B1_1 C1B1_2 B4B1_0 B4B1_1 B4B1_2 A1B1_0 A1B1_1 A1B1_2 B2B1_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_18_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_19_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_10_2 :B1_20_0 :B1_14_0 :B1_15_0 :B1_21_0 :B1_22_0" shape="193.85,133.30 193.85,114.70 188.56,114.14 185.00,112.57 182.46,110.10 180.23,106.88 177.60,103.04 173.87,98.72 160.72,111.87 161.85,113.44 161.84,113.99 161.46,114.39 160.69,114.62 159.55,114.70 159.55,133.30 161.46,133.61 161.84,134.01 161.85,134.56 161.47,135.26 160.72,136.13 173.87,149.28 178.87,144.40 183.19,140.40 186.86,137.30 189.85,135.08 192.19,133.74">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="110000000100000000" foes="111110000110000000" cont="0"/>
        <request index="2"  response="110000000100000000" foes="111110000110000000" cont="0"/>
        <request index="3"  response="110000000100000000" foes="111110000110000000" cont="0"/>
        <request index="4"  response="110001110100000000" foes="110001110110000000" cont="1"/>
        <request index="5"  response="000001110000000000" foes="110001110000000000" cont="0"/>
        <request index="6"  response="000001110000000000" foes="110001110000000000" cont="0"/>
        <request index="7"  response="000001110000011110" foes="110001110000011110" cont="0"/>
        <request index="8"  response="001011110000011110" foes="001011110000011110" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="110000000100000000" foes="111000000111110000" cont="0"/>
        <request index="11" response="110000000100000000" foes="111000000111110000" cont="0"/>
        <request index="12" response="110000000100000000" foes="111000000111110000" cont="0"/>
        <request index="13" response="110000000100001110" foes="111000000100001110" cont="1"/>
        <request index="14" response="000000000000001110" foes="000000000000001110" cont="0"/>
        <request index="15" response="000011110000001110" foes="000011110100001110" cont="0"/>
        <request index="16" response="000011110011111110" foes="000011110011111110" cont="1"/>
        <request index="17" response="000011110011111110" foes="000011110011111110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="124.00" y="186.00" incLanes="C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A1B2_0 A1B2_1 A1B2_2 B3B2_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_1_2 :B2_18_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_19_0 :B2_9_0 :B2_10_0 :B2_10_1 :B2_10_2 :B2_20_0 :B2_14_0 :B2_15_0 :B2_21_0 :B2_22_0" shape="114.70,193.85 133.30,193.85 133.86,188.56 135.43,185.00 137.90,182.46 141.12,180.23 144.96,177.60 149.28,173.87 136.13,160.72 134.56,161.85 134.01,161.84 133.61,161.46 133.38,160.69 133.30,159.55 114.70,159.55 114.39,161.46 113.99,161.84 113.44,161.85 112.74,161.47 111.87,160.72 98.72,173.87 103.04,177.60 106.88,180.23 110.10,182.46 112.57,185.00 114.14,188.56">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="110000000100000000" foes="111110000110000000" cont="0"/>
        <request index="2"  response="110000000100000000" foes="111110000110000000" cont="0"/>
        <request index="3"  response="110000000100000000" foes="111110000110000000" cont="0"/>
        <request index="4"  response="110001110100000000" foes="110001110110000000" cont="1"/>
        <request index="5"  response="000001110000000000" foes="110001110000000000" cont="0"/>
        <request index="6"  response="000001110000000000" foes="110001110000000000" cont="0"/>
        <request index="7"  response="000001110000011110" foes="110001110000011110" cont="0"/>
        <request index="8"  response="001011110000011110" foes="001011110000011110" cont="1"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="110000000100000000" foes="111000000111110000" cont="0"/>
        <request index="11" response="110000000100000000" foes="111000000111110000" cont="0"/>
        <request index="12" response="110000000100000000" foes="111000000111110000" cont="0"/>
        <request index="13" response="110000000100001110" foes="111000000100001110" cont="1"/>
        <request index="14" response="000000000000001110" foes="000000000000001110" cont="0"/>
        <request index="15" response="000011110000001110" foes="000011110100001110" cont="0"/>
        <request index="16" response="000011110011111110" foes="000011110011111110" cont="1"/>
        <request index="17" response="000011110011111110" foes="000011110011111110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="62.00" y="124.00" incLanes="B2B3_0 B2B3_1 B2B3_2 A1B3_0 A1B3_1 A1B3_2 B4B3_0 B4B3_1 B4B3_2 C3B3_0 C3B3_1 C3B3_2" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_18_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_5_2 :B3_19_0 :B3_9_0 :B3_10_0 :B3_20_0 :B3_21_0 :B3_13_0 :B3_14_0 :B3_14_1 :B3_14_2 :B3_22_0" shape="74.13,149.28 87.28,136.13 86.15,134.56 86.16,134.01 86.54,133.61 87.31,133.38 88.45,133.30 88.45,114.70 86.54,114.39 86.16,113.99 86.15,113.44 86.53,112.74 87.28,111.87 74.13,98.72 69.13,103.60 64.81,107.60 61.14,110.70 58.15,112.92 55.81,114.26 54.15,114.70 54.15,133.30 58.15,135.08 61.14,137.30 64.81,140.40 69.13,144.40">
        <request index="0"  response="000000000011100000" foes="000001100011100000" cont="0"/>
        <request index="1"  response="000000000011100000" foes="000001100011100000" cont="0"/>
        <request index="2"  response="111100000011100000" foes="111101100011100000" cont="0"/>
        <request index="3"  response="111100010111100000" foes="111100010111100000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="5"  response="000001100000001000" foes="100001110000001111" cont="0"/>
        <request index="6"  response="000001100000001000" foes="100001110000001111" cont="0"/>
        <request index="7"  response="000001100000001000" foes="100001110000001111" cont="0"/>
        <request index="8"  response="011101100000001000" foes="011101110000001000" cont="1"/>
        <request index="9"  response="011100000000000000" foes="011100000000000000" cont="0"/>
        <request index="10" response="011100000111100000" foes="011100000111101000" cont="0"/>
        <request index="11" response="111100000111100111" foes="111100000111100111" cont="1"/>
        <request index="12" response="111100000111100111" foes="111100000111100111" cont="1"/>
        <request index="13" response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="14" response="000001100000001000" foes="000001111100001100" cont="0"/>
        <request index="15" response="000001100000001000" foes="000001111100001100" cont="0"/>
        <request index="16" response="000001100000001000" foes="000001111100001100" cont="0"/>
        <request index="17" response="000001100011101000" foes="000001100011101100" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="124.00" y="62.00" incLanes="A1B4_0 A1B4_1 A1B4_2 B1B4_0 B1B4_1 B1B4_2 C4B4_0 C4B4_1 C4B4_2 B3B4_0 B3B4_1 B3B4_2" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_1_2 :B4_18_0 :B4_5_0 :B4_6_0 :B4_19_0 :B4_7_1 :B4_9_0 :B4_10_0 :B4_10_1 :B4_10_2 :B4_20_0 :B4_14_0 :B4_14_1 :B4_16_0 :B4_21_0" shape="114.70,88.45 133.30,88.45 133.61,86.54 134.01,86.16 134.56,86.15 135.26,86.53 136.13,87.28 149.28,74.13 144.96,70.40 141.12,67.77 137.90,65.54 135.43,63.00 133.86,59.44 133.30,54.15 114.70,54.15 112.92,58.15 110.70,61.14 107.60,64.81 103.60,69.13 98.72,74.13 111.87,87.28 113.44,86.15 113.99,86.16 114.39,86.54 114.62,87.31">
        <request index="0"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="1"  response="100000000010000000" foes="111110000111000000" cont="0"/>
        <request index="2"  response="100000000010000000" foes="111110000111000000" cont="0"/>
        <request index="3"  response="100000000010000000" foes="111110000111000000" cont="0"/>
        <request index="4"  response="100001110010000000" foes="100001110111000000" cont="1"/>
        <request index="5"  response="000001110000000000" foes="000001110000000000" cont="0"/>
        <request index="6"  response="000001110000011110" foes="100001110000011110" cont="0"/>
        <request index="7"  response="011111110000011110" foes="011111110000011110" cont="1"/>
        <request index="8"  response="011111110000011110" foes="011111110000011110" cont="0"/>
        <request index="9"  response="000000000000000000" foes="000000000000000000" cont="0"/>
        <request index="10" response="100000000010000000" foes="110000000111110000" cont="0"/>
        <request index="11" response="100000000010000000" foes="110000000111110000" cont="0"/>
        <request index="12" response="100000000010000000" foes="110000000111110000" cont="0"/>
        <request index="13" response="100000000010001110" foes="110000000110001110" cont="1"/>
        <request index="14" response="000000000000001110" foes="000000000110001110" cont="0"/>
        <request index="15" response="000000000000001110" foes="000000000110001110" cont="0"/>
        <request index="16" response="000011110010001110" foes="000011110110001110" cont="0"/>
        <request index="17" response="000011110001011110" foes="000011110001011110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="248.00" y="124.00" incLanes="C4C1_0 C4C1_1 C4C1_2 B1C1_0 B1C1_1 B1C1_2 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_0_1 :C1_12_0 :C1_13_0 :C1_4_0 :C1_4_1 :C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_9_1 :C1_9_2" shape="235.87,98.72 222.72,111.87 223.85,113.44 223.84,113.99 223.46,114.39 222.69,114.62 221.55,114.70 221.55,133.30 223.46,133.61 223.84,134.01 223.85,134.56 223.47,135.26 222.72,136.13 235.87,149.28 242.89,140.85 247.11,132.43 248.51,124.00 247.11,115.57 242.89,107.15">
        <request index="0"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="2"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="3"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="4"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="5"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="6"  response="111000001111" foes="111000001111" cont="0"/>
        <request index="7"  response="111000001111" foes="111000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000011111100" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000011111100" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="124.00" y="248.00" incLanes="C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_0_1 :C2_12_0 :C2_13_0 :C2_4_0 :C2_4_1 :C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_9_1 :C2_9_2" shape="149.28,235.87 136.13,222.72 134.56,223.85 134.01,223.84 133.61,223.46 133.38,222.69 133.30,221.55 114.70,221.55 114.39,223.46 113.99,223.84 113.44,223.85 112.74,223.47 111.87,222.72 98.72,235.87 107.15,242.89 115.57,247.11 124.00,248.51 132.43,247.11 140.85,242.89">
        <request index="0"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="2"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="3"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="4"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="5"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="6"  response="111000001111" foes="111000001111" cont="0"/>
        <request index="7"  response="111000001111" foes="111000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000011111100" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000011111100" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="0.00" y="124.00" incLanes="C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 C4C3_0 C4C3_1 C4C3_2" intLanes=":C3_0_0 :C3_0_1 :C3_12_0 :C3_13_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_6_1 :C3_8_0 :C3_9_0 :C3_9_1 :C3_9_2" shape="12.13,149.28 25.28,136.13 24.15,134.56 24.16,134.01 24.54,133.61 25.31,133.38 26.45,133.30 26.45,114.70 24.54,114.39 24.16,113.99 24.15,113.44 24.53,112.74 25.28,111.87 12.13,98.72 5.11,107.15 0.89,115.57 -0.51,124.00 0.89,132.43 5.11,140.85">
        <request index="0"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000011000000" cont="0"/>
        <request index="2"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="3"  response="111000000000" foes="111011000000" cont="1"/>
        <request index="4"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="5"  response="111000000000" foes="111000000000" cont="0"/>
        <request index="6"  response="111000001111" foes="111000001111" cont="0"/>
        <request index="7"  response="111000001111" foes="111000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000011111100" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000011111100" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="124.00" y="0.00" incLanes="B4C4_0 B4C4_1 B4C4_2 C1C4_0 C1C4_1 C1C4_2 C3C4_0 C3C4_1 C3C4_2" intLanes=":C4_0_0 :C4_0_1 :C4_2_0 :C4_2_1 :C4_4_0 :C4_5_0 :C4_5_1 :C4_5_2 :C4_8_0 :C4_8_1 :C4_12_0 :C4_13_0" shape="114.70,26.45 133.30,26.45 133.61,24.54 134.01,24.16 134.56,24.15 135.26,24.53 136.13,25.28 149.28,12.13 140.85,5.11 132.43,0.89 124.00,-0.51 115.57,0.89 107.15,5.11 98.72,12.13 111.87,25.28 113.44,24.15 113.99,24.16 114.39,24.54 114.62,25.31">
        <request index="0"  response="000011100000" foes="000011100000" cont="0"/>
        <request index="1"  response="000011100000" foes="000011100000" cont="0"/>
        <request index="2"  response="111111100000" foes="111111100000" cont="0"/>
        <request index="3"  response="111111100000" foes="111111100000" cont="0"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000001111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000001111" cont="0"/>
        <request index="7"  response="000000000000" foes="110000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001100" cont="0"/>
        <request index="9"  response="000000000000" foes="000000001100" cont="0"/>
        <request index="10" response="000011100000" foes="000011101100" cont="1"/>
        <request index="11" response="000011100000" foes="000011101100" cont="1"/>
    </junction>

    <junction id=":B1_18_0" type="internal" x="191.08" y="124.87" incLanes=":B1_4_0 A1B1_0 A1B1_1 A1B1_2" intLanes=":B1_7_0 :B1_8_0 :B1_10_0 :B1_10_1 :B1_10_2 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_19_0" type="internal" x="172.35" y="115.89" incLanes=":B1_8_0 B2B1_0 B2B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_4_0 :B1_10_0 :B1_10_1 :B1_10_2 :B1_13_0 :B1_14_0 :B1_15_0"/>
    <junction id=":B1_20_0" type="internal" x="162.21" y="123.13" incLanes=":B1_13_0 C1B1_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_8_0 :B1_15_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_21_0" type="internal" x="178.53" y="126.66" incLanes=":B1_16_0 B4B1_0 B4B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_10_0 :B1_10_1 :B1_10_2 :B1_13_0"/>
    <junction id=":B1_22_0" type="internal" x="177.33" y="131.47" incLanes=":B1_16_1 B4B1_0 B4B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_10_0 :B1_10_1 :B1_10_2 :B1_13_0"/>
    <junction id=":B2_18_0" type="internal" x="123.13" y="191.08" incLanes=":B2_4_0 A1B2_0 A1B2_1 A1B2_2" intLanes=":B2_7_0 :B2_8_0 :B2_10_0 :B2_10_1 :B2_10_2 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_19_0" type="internal" x="132.11" y="172.35" incLanes=":B2_8_0 B3B2_0 B3B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_1_2 :B2_4_0 :B2_10_0 :B2_10_1 :B2_10_2 :B2_13_0 :B2_14_0 :B2_15_0"/>
    <junction id=":B2_20_0" type="internal" x="124.87" y="162.21" incLanes=":B2_13_0 C2B2_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_1_2 :B2_8_0 :B2_15_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_21_0" type="internal" x="121.34" y="178.53" incLanes=":B2_16_0 B1B2_0 B1B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_1_2 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_10_0 :B2_10_1 :B2_10_2 :B2_13_0"/>
    <junction id=":B2_22_0" type="internal" x="119.60" y="178.06" incLanes=":B2_16_1 B1B2_0 B1B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_1_2 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_10_0 :B2_10_1 :B2_10_2 :B2_13_0"/>
    <junction id=":B3_18_0" type="internal" x="75.65" y="132.11" incLanes=":B3_3_0 B4B3_0 B4B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_5_2 :B3_8_0 :B3_9_0 :B3_10_0 :B3_14_0 :B3_14_1 :B3_14_2 :B3_17_0"/>
    <junction id=":B3_19_0" type="internal" x="85.79" y="124.87" incLanes=":B3_8_0 C3B3_0 C3B3_1 C3B3_2" intLanes=":B3_3_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_14_0 :B3_14_1 :B3_14_2"/>
    <junction id=":B3_20_0" type="internal" x="69.47" y="121.34" incLanes=":B3_11_0 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_5_0 :B3_5_1 :B3_5_2 :B3_8_0 :B3_14_0 :B3_14_1 :B3_14_2 :B3_17_0"/>
    <junction id=":B3_21_0" type="internal" x="70.67" y="116.53" incLanes=":B3_11_1 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_5_0 :B3_5_1 :B3_5_2 :B3_8_0 :B3_14_0 :B3_14_1 :B3_14_2 :B3_17_0"/>
    <junction id=":B3_22_0" type="internal" x="56.92" y="123.13" incLanes=":B3_17_0 A1B3_0 A1B3_1 A1B3_2" intLanes=":B3_2_0 :B3_3_0 :B3_5_0 :B3_5_1 :B3_5_2 :B3_11_0 :B3_11_1"/>
    <junction id=":B4_18_0" type="internal" x="123.13" y="85.79" incLanes=":B4_4_0 C4B4_0 C4B4_1 C4B4_2" intLanes=":B4_6_0 :B4_7_0 :B4_7_1 :B4_10_0 :B4_10_1 :B4_10_2 :B4_17_0"/>
    <junction id=":B4_19_0" type="internal" x="120.08" y="58.36" incLanes=":B4_7_0 B3B4_0 B3B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_1_2 :B4_4_0 :B4_10_0 :B4_10_1 :B4_10_2 :B4_13_0 :B4_14_0 :B4_14_1 :B4_16_0"/>
    <junction id=":B4_20_0" type="internal" x="124.87" y="56.92" incLanes=":B4_13_0 A1B4_0 A1B4_1 A1B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_1_2 :B4_7_0 :B4_7_1 :B4_16_0 :B4_17_0"/>
    <junction id=":B4_21_0" type="internal" x="115.89" y="75.65" incLanes=":B4_17_0 B1B4_0 B1B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_1_2 :B4_4_0 :B4_5_0 :B4_6_0 :B4_10_0 :B4_10_1 :B4_10_2 :B4_13_0"/>
    <junction id=":C1_12_0" type="internal" x="233.78" y="109.76" incLanes=":C1_2_0 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_6_0 :C1_6_1 :C1_9_0 :C1_9_1 :C1_9_2"/>
    <junction id=":C1_13_0" type="internal" x="233.35" y="109.19" incLanes=":C1_2_1 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_6_0 :C1_6_1 :C1_9_0 :C1_9_1 :C1_9_2"/>
    <junction id=":C2_12_0" type="internal" x="138.24" y="233.78" incLanes=":C2_2_0 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_6_0 :C2_6_1 :C2_9_0 :C2_9_1 :C2_9_2"/>
    <junction id=":C2_13_0" type="internal" x="138.81" y="233.35" incLanes=":C2_2_1 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_6_0 :C2_6_1 :C2_9_0 :C2_9_1 :C2_9_2"/>
    <junction id=":C3_12_0" type="internal" x="14.22" y="138.24" incLanes=":C3_2_0 C4C3_0 C4C3_1 C4C3_2" intLanes=":C3_6_0 :C3_6_1 :C3_9_0 :C3_9_1 :C3_9_2"/>
    <junction id=":C3_13_0" type="internal" x="14.65" y="138.81" incLanes=":C3_2_1 C4C3_0 C4C3_1 C4C3_2" intLanes=":C3_6_0 :C3_6_1 :C3_9_0 :C3_9_1 :C3_9_2"/>
    <junction id=":C4_12_0" type="internal" x="109.76" y="14.22" incLanes=":C4_10_0 C1C4_0 C1C4_1 C1C4_2" intLanes=":C4_2_0 :C4_2_1 :C4_5_0 :C4_5_1 :C4_5_2"/>
    <junction id=":C4_13_0" type="internal" x="109.19" y="14.65" incLanes=":C4_10_1 C1C4_0 C1C4_1 C1C4_2" intLanes=":C4_2_0 :C4_2_1 :C4_5_0 :C4_5_1 :C4_5_2"/>

    <connection from="A1B1" to="B1B4" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_1" tl="B1" linkIndex="11" dir="s" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_10_2" tl="B1" linkIndex="12" dir="s" state="O"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_10_1" tl="B2" linkIndex="11" dir="s" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="2" toLane="2" via=":B2_10_2" tl="B2" linkIndex="12" dir="s" state="O"/>
    <connection from="A1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_13_0" tl="B2" linkIndex="13" dir="l" state="o"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="2" toLane="2" via=":B3_5_2" tl="B3" linkIndex="7" dir="s" state="O"/>
    <connection from="A1B3" to="B3B4" fromLane="2" toLane="2" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="2" toLane="2" via=":B4_1_2" tl="B4" linkIndex="3" dir="s" state="O"/>
    <connection from="A1B4" to="B4B1" fromLane="2" toLane="2" via=":B4_4_0" tl="B4" linkIndex="4" dir="l" state="o"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="2" toLane="2" via=":A1_6_2" dir="s" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="2" toLane="2" via=":A1_9_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="r" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="L" state="o"/>
    <connection from="B1B2" to="B2A1" fromLane="2" toLane="2" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1B4" to="B4A1" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="r" state="o"/>
    <connection from="B1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_6_0" tl="B4" linkIndex="6" dir="R" state="o"/>
    <connection from="B1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B4" to="B4C4" fromLane="2" toLane="2" via=":B4_7_1" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C4" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1C1" to="C1C4" fromLane="1" toLane="1" via=":C1_4_1" tl="C1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_6_1" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_1" dir="s" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="2" toLane="2" via=":A1_1_2" dir="s" state="M"/>
    <connection from="B2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_4_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" tl="B1" linkIndex="14" dir="r" state="o"/>
    <connection from="B2B1" to="B1B4" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="R" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_16_0" tl="B1" linkIndex="16" dir="l" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_16_1" tl="B1" linkIndex="17" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_0_1" tl="B3" linkIndex="1" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="L" state="o"/>
    <connection from="B2B3" to="B3A1" fromLane="2" toLane="2" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_4_1" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_6_1" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_15_0" dir="r" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_16_0" dir="s" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_16_1" dir="s" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="2" toLane="2" via=":A1_16_2" dir="s" state="M"/>
    <connection from="B3A1" to="A1B2" fromLane="2" toLane="2" via=":A1_19_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_14_0" tl="B2" linkIndex="14" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="R" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_0" tl="B2" linkIndex="16" dir="l" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_16_1" tl="B2" linkIndex="17" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_14_0" tl="B4" linkIndex="14" dir="r" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_14_1" tl="B4" linkIndex="15" dir="r" state="o"/>
    <connection from="B3B4" to="B4B1" fromLane="1" toLane="1" via=":B4_16_0" tl="B4" linkIndex="16" dir="l" state="o"/>
    <connection from="B3B4" to="B4A1" fromLane="2" toLane="2" via=":B4_17_0" tl="B4" linkIndex="17" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_4_1" tl="C3" linkIndex="5" dir="r" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="l" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="2" via=":C3_6_1" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" dir="r" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_11_0" dir="s" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_11_1" dir="s" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="2" toLane="2" via=":A1_11_2" dir="s" state="M"/>
    <connection from="B4A1" to="A1B3" fromLane="2" toLane="2" via=":A1_14_0" dir="l" state="M"/>
    <connection from="B4B1" to="B1C1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="r" state="o"/>
    <connection from="B4B1" to="B1C1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="B4B1" to="B1B2" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="L" state="o"/>
    <connection from="B4B1" to="B1A1" fromLane="2" toLane="2" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="R" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="2" toLane="2" via=":B3_11_1" tl="B3" linkIndex="12" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_0_1" tl="C4" linkIndex="1" dir="r" state="o"/>
    <connection from="B4C4" to="C4C1" fromLane="2" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="B4C4" to="C4C1" fromLane="2" toLane="2" via=":C4_2_1" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_1_2" tl="B1" linkIndex="3" dir="s" state="O"/>
    <connection from="C1B1" to="B1B4" fromLane="2" toLane="2" via=":B1_4_0" tl="B1" linkIndex="4" dir="l" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="L" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_0_1" tl="C2" linkIndex="1" dir="L" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_2_1" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="O"/>
    <connection from="C1C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="R" state="O"/>
    <connection from="C1C4" to="C4C3" fromLane="1" toLane="1" via=":C4_5_1" tl="C4" linkIndex="6" dir="R" state="O"/>
    <connection from="C1C4" to="C4C3" fromLane="2" toLane="2" via=":C4_5_2" tl="C4" linkIndex="7" dir="R" state="O"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="2" toLane="2" via=":B2_1_2" tl="B2" linkIndex="3" dir="s" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_4_0" tl="B2" linkIndex="4" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C2C1" to="C1C4" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="R" state="O"/>
    <connection from="C2C1" to="C1C4" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="R" state="O"/>
    <connection from="C2C1" to="C1C4" fromLane="2" toLane="2" via=":C1_9_2" tl="C1" linkIndex="11" dir="R" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="L" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_0_1" tl="C3" linkIndex="1" dir="L" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_2_1" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="r" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_14_0" tl="B3" linkIndex="14" dir="s" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_14_1" tl="B3" linkIndex="15" dir="s" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="2" toLane="2" via=":B3_14_2" tl="B3" linkIndex="16" dir="s" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_17_0" tl="B3" linkIndex="17" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="R" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="R" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_9_2" tl="C2" linkIndex="11" dir="R" state="O"/>
    <connection from="C3C4" to="C4C1" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="O"/>
    <connection from="C3C4" to="C4C1" fromLane="1" toLane="1" via=":C4_8_1" tl="C4" linkIndex="9" dir="l" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="1" via=":C4_10_0" tl="C4" linkIndex="10" dir="l" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="2" via=":C4_10_1" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C4B4" to="B4B1" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="r" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="s" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_10_1" tl="B4" linkIndex="11" dir="s" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="2" toLane="2" via=":B4_10_2" tl="B4" linkIndex="12" dir="s" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="2" toLane="2" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="C4C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="L" state="O"/>
    <connection from="C4C1" to="C1C2" fromLane="1" toLane="1" via=":C1_0_1" tl="C1" linkIndex="1" dir="L" state="O"/>
    <connection from="C4C1" to="C1B1" fromLane="2" toLane="1" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C4C1" to="C1B1" fromLane="2" toLane="2" via=":C1_2_1" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="R" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="R" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="2" toLane="2" via=":C3_9_2" tl="C3" linkIndex="11" dir="R" state="O"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_15" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_4" to="B1B4" fromLane="0" toLane="2" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_13" to="B1B2" fromLane="0" toLane="2" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_15" to="B1B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="2" via=":B1_22_0" dir="l" state="m"/>
    <connection from=":B1_22" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="2" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_8" to="B2A1" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_13" to="B2B3" fromLane="0" toLane="2" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_14" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="2" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_2" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_3" to="B3A1" fromLane="0" toLane="2" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_8" to="B3B4" fromLane="0" toLane="2" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_9" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_11" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="l" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_11" to="B3C3" fromLane="1" toLane="2" via=":B3_21_0" dir="l" state="m"/>
    <connection from=":B3_21" to="B3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_14" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_14" to="B3A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_14" to="B3A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="2" via=":B3_22_0" dir="l" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_1" to="B4C4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4_4" to="B4B1" fromLane="0" toLane="2" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_5" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B4_7" to="B4C4" fromLane="0" toLane="1" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_7" to="B4C4" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4_13" to="B4B3" fromLane="0" toLane="2" via=":B4_20_0" dir="l" state="m"/>
    <connection from=":B4_20" to="B4B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_14" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_14" to="B4C4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_16" to="B4B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_17" to="B4A1" fromLane="0" toLane="2" via=":B4_21_0" dir="l" state="m"/>
    <connection from=":B4_21" to="B4A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C1_2" to="C1B1" fromLane="0" toLane="1" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_2" to="C1B1" fromLane="1" toLane="2" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1C4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C1_6" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_9" to="C1C4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C1_9" to="C1C4" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C2_2" to="C2B2" fromLane="0" toLane="1" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_2" to="C2B2" fromLane="1" toLane="2" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C2_6" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_6" to="C2C3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="1" toLane="2" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C4_0" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_0" to="C4C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C4_2" to="C4C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_2" to="C4C1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C4_8" to="C4C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_8" to="C4C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C4_10" to="C4B4" fromLane="0" toLane="1" via=":C4_12_0" dir="l" state="m"/>
    <connection from=":C4_12" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_10" to="C4B4" fromLane="1" toLane="2" via=":C4_13_0" dir="l" state="m"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
