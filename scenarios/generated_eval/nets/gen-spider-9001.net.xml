<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="187.69,220.65" convBoundary="0.00,0.00,419.69,441.29" origBoundary="-187.69,-220.65,232.00,220.65" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" width="3.20" shape="185.40,239.49 184.25,237.14 182.71,235.98 180.78,236.01 178.47,237.23"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.00" length="29.84" width="3.20" shape="185.40,239.49 182.90,230.96 180.89,224.98 177.51,219.98 170.94,214.41"/>
        <lane id=":A1_1_1" index="1" speed="13.00" length="31.82" width="3.20" shape="188.45,238.50 185.76,229.55 183.45,223.12 179.73,217.70 172.83,211.82"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="13.00" length="35.52" width="3.20" shape="188.45,238.50 185.84,228.91 184.97,220.65 185.84,212.38 188.45,202.79"/>
        <lane id=":A1_3_1" index="1" speed="13.00" length="35.52" width="3.20" shape="191.49,237.51 188.88,228.23 188.01,220.65 188.88,213.06 191.49,203.78"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.49" length="25.25" width="3.20" shape="191.49,237.51 191.52,231.57 194.46,225.56 199.27,220.91 204.91,219.05"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="5.93" length="9.09" width="3.20" shape="204.91,228.65 202.31,229.01 200.73,230.12 200.17,231.96 200.62,234.54"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.00" length="29.84" width="3.20" shape="204.91,228.65 196.02,228.39 189.71,228.46 183.92,230.12 176.59,234.65"/>
        <lane id=":A1_7_1" index="1" speed="13.00" length="31.82" width="3.20" shape="204.91,225.45 195.57,225.24 188.73,225.44 182.44,227.30 174.71,232.06"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.00" length="35.52" width="3.20" shape="204.91,225.45 194.98,224.96 186.85,223.23 179.26,219.85 170.94,214.41"/>
        <lane id=":A1_9_1" index="1" speed="13.00" length="35.52" width="3.20" shape="204.91,222.25 195.27,221.86 187.79,220.34 180.85,217.17 172.83,211.82"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.49" length="25.25" width="3.20" shape="204.91,222.25 199.27,220.38 194.46,215.73 191.52,209.72 191.49,203.78"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.09" width="3.20" shape="200.62,206.75 200.17,209.33 200.73,211.17 202.31,212.28 204.91,212.65"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.00" length="29.84" width="3.20" shape="200.62,206.75 197.63,215.12 195.74,221.14 195.54,227.16 197.58,235.53"/>
        <lane id=":A1_13_1" index="1" speed="13.00" length="31.82" width="3.20" shape="197.58,205.76 194.49,214.58 192.58,221.14 192.40,227.70 194.53,236.52"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="13.00" length="35.52" width="3.20" shape="197.58,205.76 194.05,215.05 189.89,222.25 184.33,228.42 176.59,234.65"/>
        <lane id=":A1_15_1" index="1" speed="13.00" length="35.52" width="3.20" shape="194.53,204.77 191.19,213.81 187.43,220.46 182.27,226.08 174.71,232.06"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.49" length="25.25" width="3.20" shape="194.53,204.77 191.01,209.55 185.11,212.69 178.48,213.62 172.83,211.82"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="5.93" length="9.09" width="3.20" shape="178.47,204.06 180.78,205.28 182.71,205.31 184.25,204.15 185.40,201.80"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="13.00" length="29.84" width="3.20" shape="178.47,204.06 185.50,209.49 190.65,213.14 196.32,215.20 204.91,215.85"/>
        <lane id=":A1_19_1" index="1" speed="13.00" length="31.82" width="3.20" shape="176.59,206.64 184.02,212.30 189.67,216.15 195.86,218.35 204.91,219.05"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="13.00" length="35.52" width="3.20" shape="176.59,206.64 184.33,212.87 189.89,219.04 194.05,226.24 197.58,235.53"/>
        <lane id=":A1_21_1" index="1" speed="13.00" length="35.52" width="3.20" shape="174.71,209.23 182.27,215.21 187.43,220.83 191.19,227.48 194.53,236.52"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="9.49" length="25.25" width="3.20" shape="174.71,209.23 178.17,214.06 179.32,220.65 178.17,227.23 174.71,232.06"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="5.93" length="9.09" width="3.20" shape="169.06,224.29 170.95,222.47 171.57,220.65 170.95,218.82 169.06,217.00"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="13.00" length="29.84" width="3.20" shape="169.06,224.29 176.40,219.28 181.47,215.51 185.18,210.76 188.45,202.79"/>
        <lane id=":A1_25_1" index="1" speed="13.00" length="31.82" width="3.20" shape="170.94,226.88 178.62,221.56 184.03,217.37 188.03,212.17 191.49,203.78"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="13.00" length="35.52" width="3.20" shape="170.94,226.88 179.26,221.44 186.85,218.06 194.98,216.33 204.91,215.85"/>
        <lane id=":A1_27_1" index="1" speed="13.00" length="35.52" width="3.20" shape="172.83,229.47 180.85,224.12 187.79,220.95 195.27,219.43 204.91,219.05"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="9.49" length="25.25" width="3.20" shape="172.83,229.47 178.48,227.67 185.11,228.60 191.01,231.74 194.53,236.52"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="13.00" length="22.35" width="3.20" shape="312.58,228.65 309.79,229.59 306.21,232.44 301.86,237.18 296.74,243.83"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.00" length="31.73" width="3.20" shape="312.58,228.65 280.85,228.65"/>
        <lane id=":B1_1_1" index="1" speed="13.00" length="31.73" width="3.20" shape="312.58,225.45 280.85,225.45"/>
        <lane id=":B1_1_2" index="2" speed="13.00" length="31.73" width="3.20" shape="312.58,222.25 280.85,222.25"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.00" length="3.18" width="3.20" shape="312.58,222.25 309.49,221.52"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.00" length="28.07" width="3.20" shape="309.49,221.52 307.47,221.05 301.83,217.46 295.66,211.48 288.97,203.11"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.00" length="22.35" width="3.20" shape="296.74,197.46 301.86,204.11 306.21,208.85 309.79,211.70 312.58,212.65"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.00" length="45.91" width="3.20" shape="294.15,199.34 299.95,210.00 301.89,220.65 299.95,231.30 294.15,241.95"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.55" length="30.55" width="3.20" shape="291.56,201.23 294.98,208.98 294.01,215.71 289.14,220.45 280.85,222.25"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="5.57" length="9.38" width="3.20" shape="280.85,212.65 283.71,212.28 285.16,211.20 285.18,209.40 283.79,206.87"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.00" length="31.73" width="3.20" shape="280.85,212.65 312.58,212.65"/>
        <lane id=":B1_9_1" index="1" speed="13.00" length="31.73" width="3.20" shape="280.85,215.85 312.58,215.85"/>
        <lane id=":B1_9_2" index="2" speed="13.00" length="31.73" width="3.20" shape="280.85,219.05 312.58,219.05"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="9.55" length="3.41" width="3.20" shape="280.85,219.05 284.18,219.77"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.55" length="27.15" width="3.20" shape="284.18,219.77 289.14,220.84 294.01,225.58 294.98,232.31 291.56,240.06"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="5.57" length="9.38" width="3.20" shape="283.79,234.42 285.18,231.89 285.16,230.09 283.71,229.01 280.85,228.65"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="13.00" length="33.74" width="3.20" shape="286.38,236.30 290.65,228.47 292.07,220.65 290.65,212.82 286.38,204.99"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="13.00" length="31.25" width="3.20" shape="288.97,238.18 295.66,229.81 301.83,223.83 307.47,220.24 312.58,219.05"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="13.00" length="22.35" width="3.20" shape="218.68,341.90 216.91,339.53 213.10,337.01 207.24,334.34 199.34,331.52"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.00" length="31.73" width="3.20" shape="218.68,341.90 208.87,311.72"/>
        <lane id=":B2_1_1" index="1" speed="13.00" length="31.73" width="3.20" shape="221.72,340.91 211.91,310.73"/>
        <lane id=":B2_1_2" index="2" speed="13.00" length="31.73" width="3.20" shape="224.76,339.92 214.96,309.74"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.00" length="3.18" width="3.20" shape="224.76,339.92 224.50,336.75"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.00" length="28.07" width="3.20" shape="224.50,336.75 224.32,334.68 225.99,328.21 229.77,320.50 235.67,311.55"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.00" length="22.35" width="3.20" shape="243.44,317.19 238.70,324.12 235.54,329.72 233.93,334.00 233.89,336.95"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.00" length="45.91" width="3.20" shape="240.85,315.31 232.51,324.12 222.98,329.25 212.25,330.70 200.33,328.47"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.55" length="30.55" width="3.20" shape="238.26,313.43 231.94,319.08 225.24,320.23 219.22,317.07 214.96,309.74"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="5.57" length="9.38" width="3.20" shape="224.09,306.77 225.32,309.38 226.79,310.42 228.52,309.89 230.49,307.79"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.00" length="31.73" width="3.20" shape="224.09,306.77 233.89,336.95"/>
        <lane id=":B2_9_1" index="1" speed="13.00" length="31.73" width="3.20" shape="221.04,307.76 230.85,337.94"/>
        <lane id=":B2_9_2" index="2" speed="13.00" length="31.73" width="3.20" shape="218.00,308.75 227.81,338.93"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="9.55" length="3.41" width="3.20" shape="218.00,308.75 218.34,312.14"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.55" length="27.15" width="3.20" shape="218.34,312.14 218.86,317.18 215.85,323.28 209.75,326.29 201.32,325.43"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="5.57" length="9.38" width="3.20" shape="204.29,316.30 207.12,316.84 208.83,316.26 209.41,314.55 208.87,311.72"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="13.00" length="33.74" width="3.20" shape="203.30,319.34 212.06,320.98 219.95,319.92 226.95,316.14 233.08,309.67"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="13.00" length="31.25" width="3.20" shape="202.31,322.39 212.34,326.16 219.93,330.18 225.09,334.43 227.81,338.93"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="13.00" length="22.35" width="3.20" shape="113.10,303.49 105.05,301.13 98.74,299.85 94.17,299.65 91.35,300.53"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.00" length="45.91" width="3.20" shape="114.09,300.45 103.13,295.25 95.31,287.77 90.61,278.01 89.05,265.99"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="9.55" length="30.55" width="3.20" shape="115.07,297.41 107.75,293.14 104.58,287.13 105.74,280.43 111.38,274.11"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.57" length="9.38" width="3.20" shape="117.03,281.87 114.92,283.85 114.39,285.57 115.43,287.05 118.04,288.28"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.00" length="31.73" width="3.20" shape="117.03,281.87 91.35,300.53"/>
        <lane id=":B3_4_1" index="1" speed="13.00" length="31.73" width="3.20" shape="115.15,279.29 89.47,297.94"/>
        <lane id=":B3_4_2" index="2" speed="13.00" length="31.73" width="3.20" shape="113.27,276.70 87.59,295.35"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.55" length="3.41" width="3.20" shape="113.27,276.70 110.15,278.07"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.55" length="27.15" width="3.20" shape="110.15,278.07 105.51,280.12 98.78,279.15 94.04,274.27 92.25,265.99"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="5.57" length="9.38" width="3.20" shape="101.85,265.99 102.21,268.85 103.29,270.29 105.10,270.32 107.62,268.93"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.00" length="33.74" width="3.20" shape="98.65,265.99 99.80,274.83 103.25,282.00 109.00,287.50 117.05,291.32"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.00" length="31.25" width="3.20" shape="95.45,265.99 94.96,276.69 93.48,285.16 91.03,291.37 87.59,295.35"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="13.00" length="22.35" width="3.20" shape="81.95,287.58 83.65,285.17 84.87,280.77 85.60,274.37 85.85,265.99"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="13.00" length="31.73" width="3.20" shape="81.95,287.58 107.62,268.93"/>
        <lane id=":B3_12_1" index="1" speed="13.00" length="31.73" width="3.20" shape="83.83,290.17 109.50,271.52"/>
        <lane id=":B3_12_2" index="2" speed="13.00" length="31.73" width="3.20" shape="85.71,292.76 111.38,274.11"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="13.00" length="3.18" width="3.20" shape="85.71,292.76 88.64,291.53"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="13.00" length="28.07" width="3.20" shape="88.64,291.53 90.55,290.72 97.23,290.31 105.73,291.52 116.06,294.36"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="13.00" length="22.35" width="3.20" shape="85.85,175.30 85.60,166.92 84.87,160.52 83.65,156.12 81.95,153.71"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.00" length="45.91" width="3.20" shape="89.05,175.30 90.61,163.28 95.31,153.52 103.13,146.04 114.09,140.84"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="9.55" length="30.55" width="3.20" shape="92.25,175.30 94.04,167.02 98.78,162.14 105.51,161.17 113.27,164.59"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.57" length="9.38" width="3.20" shape="107.62,172.36 105.10,170.97 103.29,171.00 102.21,172.44 101.85,175.30"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.00" length="31.73" width="3.20" shape="107.62,172.36 81.95,153.71"/>
        <lane id=":B4_4_1" index="1" speed="13.00" length="31.73" width="3.20" shape="109.50,169.77 83.83,151.12"/>
        <lane id=":B4_4_2" index="2" speed="13.00" length="31.73" width="3.20" shape="111.38,167.18 85.71,148.53"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.55" length="3.41" width="3.20" shape="111.38,167.18 109.11,164.64"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="9.55" length="27.15" width="3.20" shape="109.11,164.64 105.74,160.86 104.58,154.16 107.75,148.15 115.07,143.88"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="5.57" length="9.38" width="3.20" shape="118.04,153.01 115.43,154.24 114.39,155.72 114.92,157.44 117.03,159.42"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.00" length="33.74" width="3.20" shape="117.05,149.97 109.00,153.79 103.25,159.29 99.80,166.46 98.65,175.30"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.00" length="31.25" width="3.20" shape="116.06,146.93 105.73,149.77 97.23,150.98 90.55,150.57 85.71,148.53"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="13.00" length="22.35" width="3.20" shape="91.35,140.76 94.17,141.64 98.74,141.44 105.05,140.16 113.10,137.80"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="13.00" length="31.73" width="3.20" shape="91.35,140.76 117.03,159.42"/>
        <lane id=":B4_12_1" index="1" speed="13.00" length="31.73" width="3.20" shape="89.47,143.35 115.15,162.00"/>
        <lane id=":B4_12_2" index="2" speed="13.00" length="31.73" width="3.20" shape="87.59,145.94 113.27,164.59"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="13.00" length="3.18" width="3.20" shape="87.59,145.94 89.67,148.35"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="13.00" length="28.07" width="3.20" shape="89.67,148.35 91.03,149.92 93.48,156.13 94.96,164.60 95.45,175.30"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" width="3.20" shape="230.49,133.50 228.52,131.40 226.79,130.87 225.32,131.91 224.09,134.52"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.00" length="33.74" width="3.20" shape="233.08,131.62 226.95,125.15 219.95,121.37 212.06,120.31 203.30,121.95"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="13.00" length="31.25" width="3.20" shape="235.67,129.74 229.77,120.79 225.99,113.08 224.32,106.61 224.76,101.37"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="13.00" length="22.35" width="3.20" shape="233.89,104.34 233.93,107.29 235.54,111.57 238.70,117.17 243.44,124.10"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.00" length="31.73" width="3.20" shape="233.89,104.34 224.09,134.52"/>
        <lane id=":B5_4_1" index="1" speed="13.00" length="31.73" width="3.20" shape="230.85,103.35 221.04,133.53"/>
        <lane id=":B5_4_2" index="2" speed="13.00" length="31.73" width="3.20" shape="227.81,102.36 218.00,132.54"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="13.00" length="3.18" width="3.20" shape="227.81,102.36 226.16,105.08"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="13.00" length="28.07" width="3.20" shape="226.16,105.08 225.09,106.86 219.93,111.11 212.34,115.13 202.31,118.90"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="13.00" length="22.35" width="3.20" shape="199.34,109.77 207.24,106.95 213.10,104.28 216.91,101.76 218.68,99.39"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="13.00" length="45.91" width="3.20" shape="200.33,112.82 212.25,110.59 222.98,112.04 232.51,117.17 240.85,125.98"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="9.55" length="30.55" width="3.20" shape="201.32,115.86 209.75,115.00 215.85,118.01 218.86,124.11 218.00,132.54"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="5.57" length="9.38" width="3.20" shape="208.87,129.57 209.41,126.74 208.83,125.03 207.12,124.45 204.29,124.99"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="13.00" length="31.73" width="3.20" shape="208.87,129.57 218.68,99.39"/>
        <lane id=":B5_12_1" index="1" speed="13.00" length="31.73" width="3.20" shape="211.91,130.56 221.72,100.38"/>
        <lane id=":B5_12_2" index="2" speed="13.00" length="31.73" width="3.20" shape="214.96,131.55 224.76,101.37"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="9.55" length="3.41" width="3.20" shape="214.96,131.55 216.67,128.61"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" speed="9.55" length="27.15" width="3.20" shape="216.67,128.61 219.22,124.23 225.24,121.06 231.94,122.21 238.26,127.86"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="13.00" length="49.96" width="3.20" shape="412.74,197.46 419.05,209.05 421.16,220.65 419.05,232.24 412.74,243.83"/>
        <lane id=":C1_0_1" index="1" speed="13.00" length="45.91" width="3.20" shape="410.15,199.34 415.95,210.00 417.89,220.65 415.95,231.30 410.15,241.95"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="10.09" length="9.51" width="3.20" shape="407.56,201.23 411.53,209.86"/>
        <lane id=":C1_2_1" index="1" speed="9.55" length="8.09" width="3.20" shape="407.56,201.23 410.82,208.63"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="10.09" length="24.79" width="3.20" shape="411.53,209.86 411.60,210.03 410.97,217.80 405.95,223.33 396.85,225.45"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="9.55" length="22.46" width="3.20" shape="410.82,208.63 410.98,208.98 410.01,215.71 405.14,220.45 396.85,222.25"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="5.57" length="9.38" width="3.20" shape="396.85,212.65 399.71,212.28 401.16,211.20 401.18,209.40 399.79,206.87"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="10.59" length="37.94" width="3.20" shape="396.85,215.85 407.14,218.07 413.19,223.96 414.40,232.31 410.15,241.95"/>
        <lane id=":C1_5_1" index="1" speed="9.55" length="30.55" width="3.20" shape="396.85,219.05 405.14,220.84 410.01,225.58 410.98,232.31 407.56,240.06"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="5.57" length="9.38" width="3.20" shape="399.79,234.42 401.18,231.89 401.16,230.09 399.71,229.01 396.85,228.65"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="12.98" length="29.69" width="3.20" shape="399.79,234.42 403.55,227.53 404.80,220.65 403.55,213.76 399.79,206.87"/>
        <lane id=":C1_8_1" index="1" speed="13.00" length="33.74" width="3.20" shape="402.38,236.30 406.65,228.47 408.07,220.65 406.65,212.82 402.38,204.99"/>
        <lane id=":C1_8_2" index="2" speed="13.00" length="37.80" width="3.20" shape="404.97,238.18 409.75,229.41 411.34,220.65 409.75,211.88 404.97,203.11"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="13.00" length="49.96" width="3.20" shape="279.28,427.51 270.21,437.10 259.84,442.69 248.16,444.27 235.19,441.84"/>
        <lane id=":C2_0_1" index="1" speed="13.00" length="45.91" width="3.20" shape="276.69,425.63 268.36,434.44 258.83,439.57 248.10,441.03 236.18,438.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="10.09" length="9.51" width="3.20" shape="274.10,423.75 267.11,430.19"/>
        <lane id=":C2_2_1" index="1" speed="9.55" length="8.09" width="3.20" shape="274.10,423.75 268.07,429.14"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="10.09" length="24.79" width="3.20" shape="267.11,430.19 266.98,430.32 259.39,432.11 252.58,429.05 247.76,421.05"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="9.55" length="22.46" width="3.20" shape="268.07,429.14 267.78,429.40 261.08,430.56 255.07,427.39 250.80,420.06"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="5.57" length="9.38" width="3.20" shape="259.93,417.09 261.16,419.70 262.64,420.74 264.36,420.21 266.34,418.11"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="10.59" length="37.94" width="3.20" shape="256.89,418.08 257.95,428.56 254.22,436.13 246.65,439.86 236.18,438.80"/>
        <lane id=":C2_5_1" index="1" speed="9.55" length="30.55" width="3.20" shape="253.85,419.07 254.70,427.51 251.70,433.61 245.60,436.61 237.17,435.75"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="5.57" length="9.38" width="3.20" shape="240.13,426.62 242.97,427.16 244.67,426.58 245.26,424.87 244.72,422.04"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="12.98" length="29.69" width="3.20" shape="240.13,426.62 247.84,428.06 254.78,427.13 260.95,423.81 266.34,418.11"/>
        <lane id=":C2_8_1" index="1" speed="13.00" length="33.74" width="3.20" shape="239.14,429.67 247.91,431.30 255.79,430.24 262.80,426.47 268.93,419.99"/>
        <lane id=":C2_8_2" index="2" speed="13.00" length="37.80" width="3.20" shape="238.16,432.71 247.97,434.54 256.80,433.35 264.65,429.13 271.52,421.87"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="13.00" length="49.96" width="3.20" shape="19.25,371.68 7.33,366.01 -1.19,357.87 -6.30,347.26 -8.00,334.17"/>
        <lane id=":C3_0_1" index="1" speed="13.00" length="45.91" width="3.20" shape="20.24,368.63 9.28,363.43 1.46,355.95 -3.24,346.20 -4.80,334.17"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="10.09" length="9.51" width="3.20" shape="21.23,365.59 12.94,360.93"/>
        <lane id=":C3_2_1" index="1" speed="9.55" length="8.09" width="3.20" shape="21.23,365.59 14.24,361.52"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="10.09" length="24.79" width="3.20" shape="12.94,360.93 12.78,360.84 8.73,354.18 9.54,346.76 15.66,339.70"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="9.55" length="22.46" width="3.20" shape="14.24,361.52 13.90,361.33 10.73,355.31 11.89,348.61 17.54,342.29"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.57" length="9.38" width="3.20" shape="23.18,350.06 21.08,352.03 20.55,353.76 21.59,355.23 24.20,356.46"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="10.59" length="37.94" width="3.20" shape="21.30,347.47 11.67,351.71 3.31,350.51 -2.57,344.46 -4.80,334.17"/>
        <lane id=":C3_5_1" index="1" speed="9.55" length="30.55" width="3.20" shape="19.42,344.88 11.66,348.30 4.93,347.33 0.19,342.46 -1.60,334.17"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="5.57" length="9.38" width="3.20" shape="8.00,334.17 8.36,337.03 9.44,338.48 11.25,338.50 13.78,337.11"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="12.98" length="29.69" width="3.20" shape="8.00,334.17 9.01,341.95 12.05,348.26 17.11,353.09 24.20,356.46"/>
        <lane id=":C3_8_1" index="1" speed="13.00" length="33.74" width="3.20" shape="4.80,334.17 5.95,343.01 9.40,350.18 15.15,355.68 23.21,359.50"/>
        <lane id=":C3_8_2" index="2" speed="13.00" length="37.80" width="3.20" shape="1.60,334.17 2.89,344.07 6.75,352.10 13.20,358.26 22.22,362.55"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="13.00" length="49.96" width="3.20" shape="-8.00,107.12 -6.30,94.03 -1.19,83.42 7.33,75.28 19.25,69.61"/>
        <lane id=":C4_0_1" index="1" speed="13.00" length="45.91" width="3.20" shape="-4.80,107.12 -3.24,95.09 1.46,85.34 9.28,77.86 20.24,72.66"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="10.09" length="9.51" width="3.20" shape="-1.60,107.12 0.27,97.80"/>
        <lane id=":C4_2_1" index="1" speed="9.55" length="8.09" width="3.20" shape="-1.60,107.12 0.11,99.22"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="10.09" length="24.79" width="3.20" shape="0.27,97.80 0.30,97.62 5.39,91.71 12.70,90.18 21.30,93.82"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="9.55" length="22.46" width="3.20" shape="0.11,99.22 0.19,98.83 4.93,93.96 11.66,92.99 19.42,96.41"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.57" length="9.38" width="3.20" shape="13.78,104.18 11.25,102.79 9.44,102.81 8.36,104.26 8.00,107.12"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="10.59" length="37.94" width="3.20" shape="15.66,101.59 8.64,93.74 7.21,85.42 11.14,77.95 20.24,72.66"/>
        <lane id=":C4_5_1" index="1" speed="9.55" length="30.55" width="3.20" shape="17.54,99.00 11.89,92.68 10.73,85.98 13.90,79.96 21.23,75.70"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="5.57" length="9.38" width="3.20" shape="24.20,84.83 21.59,86.06 20.55,87.53 21.08,89.26 23.18,91.23"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="12.98" length="29.69" width="3.20" shape="24.20,84.83 17.11,88.20 12.05,93.03 9.01,99.34 8.00,107.12"/>
        <lane id=":C4_8_1" index="1" speed="13.00" length="33.74" width="3.20" shape="23.21,81.79 15.15,85.61 9.40,91.11 5.95,98.28 4.80,107.12"/>
        <lane id=":C4_8_2" index="2" speed="13.00" length="37.80" width="3.20" shape="22.22,78.74 13.20,83.03 6.75,89.19 2.89,97.22 1.60,107.12"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.57" length="9.38" width="3.20" shape="266.34,23.18 264.36,21.08 262.64,20.55 261.16,21.59 259.93,24.20"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="12.98" length="29.69" width="3.20" shape="266.34,23.18 260.95,17.48 254.78,14.16 247.84,13.23 240.13,14.67"/>
        <lane id=":C5_1_1" index="1" speed="13.00" length="33.74" width="3.20" shape="268.93,21.30 262.80,14.82 255.79,11.05 247.91,9.99 239.14,11.62"/>
        <lane id=":C5_1_2" index="2" speed="13.00" length="37.80" width="3.20" shape="271.52,19.42 264.65,12.16 256.80,7.94 247.97,6.75 238.16,8.58"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.00" length="49.96" width="3.20" shape="235.19,-0.55 248.16,-2.98 259.84,-1.40 270.21,4.19 279.28,13.78"/>
        <lane id=":C5_4_1" index="1" speed="13.00" length="45.91" width="3.20" shape="236.18,2.49 248.10,0.26 258.83,1.72 268.36,6.85 276.69,15.66"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="10.09" length="9.51" width="3.20" shape="237.17,5.54 246.61,4.43"/>
        <lane id=":C5_6_1" index="1" speed="9.55" length="8.09" width="3.20" shape="237.17,5.54 245.21,4.72"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="10.09" length="24.79" width="3.20" shape="246.61,4.43 246.79,4.41 253.98,7.42 257.69,13.90 256.89,23.21"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="9.55" length="22.46" width="3.20" shape="245.21,4.72 245.60,4.68 251.70,7.68 254.70,13.78 253.85,22.22"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="5.57" length="9.38" width="3.20" shape="244.72,19.25 245.26,16.42 244.67,14.71 242.97,14.13 240.13,14.67"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="10.59" length="37.94" width="3.20" shape="247.76,20.24 253.06,11.14 260.53,7.21 268.84,8.64 276.69,15.66"/>
        <lane id=":C5_9_1" index="1" speed="9.55" length="30.55" width="3.20" shape="250.80,21.23 255.07,13.90 261.08,10.73 267.78,11.89 274.10,17.54"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.00" length="75.95" width="3.20" shape="204.91,212.65 280.85,212.65"/>
        <lane id="A1B1_1" index="1" speed="13.00" length="75.95" width="3.20" shape="204.91,215.85 280.85,215.85"/>
        <lane id="A1B1_2" index="2" speed="13.00" length="75.95" width="3.20" shape="204.91,219.05 280.85,219.05"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.00" length="75.95" width="3.20" shape="200.62,234.54 224.09,306.77"/>
        <lane id="A1B2_1" index="1" speed="13.00" length="75.95" width="3.20" shape="197.58,235.53 221.04,307.76"/>
        <lane id="A1B2_2" index="2" speed="13.00" length="75.95" width="3.20" shape="194.53,236.52 218.00,308.75"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.00" length="75.95" width="3.20" shape="178.47,237.23 117.03,281.87"/>
        <lane id="A1B3_1" index="1" speed="13.00" length="75.95" width="3.20" shape="176.59,234.65 115.15,279.29"/>
        <lane id="A1B3_2" index="2" speed="13.00" length="75.95" width="3.20" shape="174.71,232.06 113.27,276.70"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.00" length="75.95" width="3.20" shape="169.06,217.00 107.62,172.36"/>
        <lane id="A1B4_1" index="1" speed="13.00" length="75.95" width="3.20" shape="170.94,214.41 109.50,169.77"/>
        <lane id="A1B4_2" index="2" speed="13.00" length="75.95" width="3.20" shape="172.83,211.82 111.38,167.18"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="13.00" length="75.95" width="3.20" shape="185.40,201.80 208.87,129.57"/>
        <lane id="A1B5_1" index="1" speed="13.00" length="75.95" width="3.20" shape="188.45,202.79 211.91,130.56"/>
        <lane id="A1B5_2" index="2" speed="13.00" length="75.95" width="3.20" shape="191.49,203.78 214.96,131.55"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.00" length="75.95" width="3.20" shape="280.85,228.65 204.91,228.65"/>
        <lane id="B1A1_1" index="1" speed="13.00" length="75.95" width="3.20" shape="280.85,225.45 204.91,225.45"/>
        <lane id="B1A1_2" index="2" speed="13.00" length="75.95" width="3.20" shape="280.85,222.25 204.91,222.25"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.00" length="90.68" width="3.20" shape="296.74,243.83 243.44,317.19"/>
        <lane id="B1B2_1" index="1" speed="13.00" length="90.68" width="3.20" shape="294.15,241.95 240.85,315.31"/>
        <lane id="B1B2_2" index="2" speed="13.00" length="90.68" width="3.20" shape="291.56,240.06 238.26,313.43"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="13.00" length="90.68" width="3.20" shape="283.79,206.87 230.49,133.50"/>
        <lane id="B1B5_1" index="1" speed="13.00" length="90.68" width="3.20" shape="286.38,204.99 233.08,131.62"/>
        <lane id="B1B5_2" index="2" speed="13.00" length="90.68" width="3.20" shape="288.97,203.11 235.67,129.74"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.00" length="84.27" width="3.20" shape="312.58,212.65 396.85,212.65"/>
        <lane id="B1C1_1" index="1" speed="13.00" length="84.27" width="3.20" shape="312.58,215.85 396.85,215.85"/>
        <lane id="B1C1_2" index="2" speed="13.00" length="84.27" width="3.20" shape="312.58,219.05 396.85,219.05"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.00" length="75.95" width="3.20" shape="208.87,311.72 185.40,239.49"/>
        <lane id="B2A1_1" index="1" speed="13.00" length="75.95" width="3.20" shape="211.91,310.73 188.45,238.50"/>
        <lane id="B2A1_2" index="2" speed="13.00" length="75.95" width="3.20" shape="214.96,309.74 191.49,237.51"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.00" length="90.68" width="3.20" shape="230.49,307.79 283.79,234.42"/>
        <lane id="B2B1_1" index="1" speed="13.00" length="90.68" width="3.20" shape="233.08,309.67 286.38,236.30"/>
        <lane id="B2B1_2" index="2" speed="13.00" length="90.68" width="3.20" shape="235.67,311.55 288.97,238.18"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.00" length="90.68" width="3.20" shape="199.34,331.52 113.10,303.49"/>
        <lane id="B2B3_1" index="1" speed="13.00" length="90.68" width="3.20" shape="200.33,328.47 114.09,300.45"/>
        <lane id="B2B3_2" index="2" speed="13.00" length="90.68" width="3.20" shape="201.32,325.43 115.07,297.41"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.00" length="84.27" width="3.20" shape="233.89,336.95 259.93,417.09"/>
        <lane id="B2C2_1" index="1" speed="13.00" length="84.27" width="3.20" shape="230.85,337.94 256.89,418.08"/>
        <lane id="B2C2_2" index="2" speed="13.00" length="84.27" width="3.20" shape="227.81,338.93 253.85,419.07"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.00" length="75.95" width="3.20" shape="107.62,268.93 169.06,224.29"/>
        <lane id="B3A1_1" index="1" speed="13.00" length="75.95" width="3.20" shape="109.50,271.52 170.94,226.88"/>
        <lane id="B3A1_2" index="2" speed="13.00" length="75.95" width="3.20" shape="111.38,274.11 172.83,229.47"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.00" length="90.68" width="3.20" shape="118.04,288.28 204.29,316.30"/>
        <lane id="B3B2_1" index="1" speed="13.00" length="90.68" width="3.20" shape="117.05,291.32 203.30,319.34"/>
        <lane id="B3B2_2" index="2" speed="13.00" length="90.68" width="3.20" shape="116.06,294.36 202.31,322.39"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.00" length="90.68" width="3.20" shape="85.85,265.99 85.85,175.30"/>
        <lane id="B3B4_1" index="1" speed="13.00" length="90.68" width="3.20" shape="89.05,265.99 89.05,175.30"/>
        <lane id="B3B4_2" index="2" speed="13.00" length="90.68" width="3.20" shape="92.25,265.99 92.25,175.30"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.00" length="84.27" width="3.20" shape="91.35,300.53 23.18,350.06"/>
        <lane id="B3C3_1" index="1" speed="13.00" length="84.27" width="3.20" shape="89.47,297.94 21.30,347.47"/>
        <lane id="B3C3_2" index="2" speed="13.00" length="84.27" width="3.20" shape="87.59,295.35 19.42,344.88"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.00" length="75.95" width="3.20" shape="117.03,159.42 178.47,204.06"/>
        <lane id="B4A1_1" index="1" speed="13.00" length="75.95" width="3.20" shape="115.15,162.00 176.59,206.64"/>
        <lane id="B4A1_2" index="2" speed="13.00" length="75.95" width="3.20" shape="113.27,164.59 174.71,209.23"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.00" length="90.68" width="3.20" shape="101.85,175.30 101.85,265.99"/>
        <lane id="B4B3_1" index="1" speed="13.00" length="90.68" width="3.20" shape="98.65,175.30 98.65,265.99"/>
        <lane id="B4B3_2" index="2" speed="13.00" length="90.68" width="3.20" shape="95.45,175.30 95.45,265.99"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.00" length="90.68" width="3.20" shape="113.10,137.80 199.34,109.77"/>
        <lane id="B4B5_1" index="1" speed="13.00" length="90.68" width="3.20" shape="114.09,140.84 200.33,112.82"/>
        <lane id="B4B5_2" index="2" speed="13.00" length="90.68" width="3.20" shape="115.07,143.88 201.32,115.86"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.00" length="84.27" width="3.20" shape="81.95,153.71 13.78,104.18"/>
        <lane id="B4C4_1" index="1" speed="13.00" length="84.27" width="3.20" shape="83.83,151.12 15.66,101.59"/>
        <lane id="B4C4_2" index="2" speed="13.00" length="84.27" width="3.20" shape="85.71,148.53 17.54,99.00"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="13.00" length="75.95" width="3.20" shape="224.09,134.52 200.62,206.75"/>
        <lane id="B5A1_1" index="1" speed="13.00" length="75.95" width="3.20" shape="221.04,133.53 197.58,205.76"/>
        <lane id="B5A1_2" index="2" speed="13.00" length="75.95" width="3.20" shape="218.00,132.54 194.53,204.77"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="13.00" length="90.68" width="3.20" shape="243.44,124.10 296.74,197.46"/>
        <lane id="B5B1_1" index="1" speed="13.00" length="90.68" width="3.20" shape="240.85,125.98 294.15,199.34"/>
        <lane id="B5B1_2" index="2" speed="13.00" length="90.68" width="3.20" shape="238.26,127.86 291.56,201.23"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.00" length="90.68" width="3.20" shape="204.29,124.99 118.04,153.01"/>
        <lane id="B5B4_1" index="1" speed="13.00" length="90.68" width="3.20" shape="203.30,121.95 117.05,149.97"/>
        <lane id="B5B4_2" index="2" speed="13.00" length="90.68" width="3.20" shape="202.31,118.90 116.06,146.93"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.00" length="84.27" width="3.20" shape="218.68,99.39 244.72,19.25"/>
        <lane id="B5C5_1" index="1" speed="13.00" length="84.27" width="3.20" shape="221.72,100.38 247.76,20.24"/>
        <lane id="B5C5_2" index="2" speed="13.00" length="84.27" width="3.20" shape="224.76,101.37 250.80,21.23"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.00" length="84.27" width="3.20" shape="396.85,228.65 312.58,228.65"/>
        <lane id="C1B1_1" index="1" speed="13.00" length="84.27" width="3.20" shape="396.85,225.45 312.58,225.45"/>
        <lane id="C1B1_2" index="2" speed="13.00" length="84.27" width="3.20" shape="396.85,222.25 312.58,222.25"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.00" length="227.05" width="3.20" shape="412.74,243.83 279.28,427.51"/>
        <lane id="C1C2_1" index="1" speed="13.00" length="227.05" width="3.20" shape="410.15,241.95 276.69,425.63"/>
        <lane id="C1C2_2" index="2" speed="13.00" length="227.05" width="3.20" shape="407.56,240.06 274.10,423.75"/>
    </edge>
    <edge id="C1C5" from="C1" to="C5" priority="-1">
        <lane id="C1C5_0" index="0" speed="13.00" length="227.05" width="3.20" shape="399.79,206.87 266.34,23.18"/>
        <lane id="C1C5_1" index="1" speed="13.00" length="227.05" width="3.20" shape="402.38,204.99 268.93,21.30"/>
        <lane id="C1C5_2" index="2" speed="13.00" length="227.05" width="3.20" shape="404.97,203.11 271.52,19.42"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.00" length="84.27" width="3.20" shape="244.72,422.04 218.68,341.90"/>
        <lane id="C2B2_1" index="1" speed="13.00" length="84.27" width="3.20" shape="247.76,421.05 221.72,340.91"/>
        <lane id="C2B2_2" index="2" speed="13.00" length="84.27" width="3.20" shape="250.80,420.06 224.76,339.92"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.00" length="227.05" width="3.20" shape="266.34,418.11 399.79,234.42"/>
        <lane id="C2C1_1" index="1" speed="13.00" length="227.05" width="3.20" shape="268.93,419.99 402.38,236.30"/>
        <lane id="C2C1_2" index="2" speed="13.00" length="227.05" width="3.20" shape="271.52,421.87 404.97,238.18"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.00" length="227.05" width="3.20" shape="235.19,441.84 19.25,371.68"/>
        <lane id="C2C3_1" index="1" speed="13.00" length="227.05" width="3.20" shape="236.18,438.80 20.24,368.63"/>
        <lane id="C2C3_2" index="2" speed="13.00" length="227.05" width="3.20" shape="237.17,435.75 21.23,365.59"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.00" length="84.27" width="3.20" shape="13.78,337.11 81.95,287.58"/>
        <lane id="C3B3_1" index="1" speed="13.00" length="84.27" width="3.20" shape="15.66,339.70 83.83,290.17"/>
        <lane id="C3B3_2" index="2" speed="13.00" length="84.27" width="3.20" shape="17.54,342.29 85.71,292.76"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.00" length="227.05" width="3.20" shape="24.20,356.46 240.13,426.62"/>
        <lane id="C3C2_1" index="1" speed="13.00" length="227.05" width="3.20" shape="23.21,359.50 239.14,429.67"/>
        <lane id="C3C2_2" index="2" speed="13.00" length="227.05" width="3.20" shape="22.22,362.55 238.16,432.71"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.00" length="227.05" width="3.20" shape="-8.00,334.17 -8.00,107.12"/>
        <lane id="C3C4_1" index="1" speed="13.00" length="227.05" width="3.20" shape="-4.80,334.17 -4.80,107.12"/>
        <lane id="C3C4_2" index="2" speed="13.00" length="227.05" width="3.20" shape="-1.60,334.17 -1.60,107.12"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.00" length="84.27" width="3.20" shape="23.18,91.23 91.35,140.76"/>
        <lane id="C4B4_1" index="1" speed="13.00" length="84.27" width="3.20" shape="21.30,93.82 89.47,143.35"/>
        <lane id="C4B4_2" index="2" speed="13.00" length="84.27" width="3.20" shape="19.42,96.41 87.59,145.94"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.00" length="227.05" width="3.20" shape="8.00,107.12 8.00,334.17"/>
        <lane id="C4C3_1" index="1" speed="13.00" length="227.05" width="3.20" shape="4.80,107.12 4.80,334.17"/>
        <lane id="C4C3_2" index="2" speed="13.00" length="227.05" width="3.20" shape="1.60,107.12 1.60,334.17"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.00" length="227.05" width="3.20" shape="19.25,69.61 235.19,-0.55"/>
        <lane id="C4C5_1" index="1" speed="13.00" length="227.05" width="3.20" shape="20.24,72.66 236.18,2.49"/>
        <lane id="C4C5_2" index="2" speed="13.00" length="227.05" width="3.20" shape="21.23,75.70 237.17,5.54"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.00" length="84.27" width="3.20" shape="259.93,24.20 233.89,104.34"/>
        <lane id="C5B5_1" index="1" speed="13.00" length="84.27" width="3.20" shape="256.89,23.21 230.85,103.35"/>
        <lane id="C5B5_2" index="2" speed="13.00" length="84.27" width="3.20" shape="253.85,22.22 227.81,102.36"/>
    </edge>
    <edge id="C5C1" from="C5" to="C1" priority="-1">
        <lane id="C5C1_0" index="0" speed="13.00" length="227.05" width="3.20" shape="279.28,13.78 412.74,197.46"/>
        <lane id="C5C1_1" index="1" speed="13.00" length="227.05" width="3.20" shape="276.69,15.66 410.15,199.34"/>
        <lane id="C5C1_2" index="2" speed="13.00" length="227.05" width="3.20" shape="274.10,17.54 407.56,201.23"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.00" length="227.05" width="3.20" shape="240.13,14.67 24.20,84.83"/>
        <lane id="C5C4_1" index="1" speed="13.00" length="227.05" width="3.20" shape="239.14,11.62 23.21,81.79"/>
        <lane id="C5C4_2" index="2" speed="13.00" length="227.05" width="3.20" shape="238.16,8.58 22.22,78.74"/>
    </edge>

    <junction id="A1" type="unregulated" x="187.69" y="220.65" incLanes="B2A1_0 B2A1_1 B2A1_2 B1A1_0 B1A1_1 B1A1_2 B5A1_0 B5A1_1 B5A1_2 B4A1_0 B4A1_1 B4A1_2 B3A1_0 B3A1_1 B3A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_15_0 :A1_15_1 :A1_17_0 :A1_18_0 :A1_19_0 :A1_19_1 :A1_21_0 :A1_21_1 :A1_23_0 :A1_24_0 :A1_25_0 :A1_25_1 :A1_27_0 :A1_27_1 :A1_29_0" shape="183.88,239.98 202.14,234.05 201.90,231.94 202.21,231.20 202.82,230.67 203.72,230.35 204.91,230.25 204.91,211.05 202.82,210.62 202.21,210.09 201.90,209.35 201.87,208.40 202.14,207.24 183.88,201.31 182.83,203.16 182.14,203.57 181.34,203.64 180.43,203.37 179.41,202.76 168.12,218.29 169.56,219.86 169.74,220.65 169.56,221.43 169.02,222.21 168.12,223.00 179.41,238.53 181.34,237.65 182.14,237.72 182.83,238.13 183.41,238.89"/>
    <junction id="B1" type="priority" x="303.69" y="220.65" incLanes="C1B1_0 C1B1_1 C1B1_2 B5B1_0 B5B1_1 B5B1_2 A1B1_0 A1B1_1 A1B1_2 B2B1_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_1_2 :B1_16_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_9_2 :B1_17_0 :B1_13_0 :B1_14_0 :B1_15_0" shape="312.58,230.25 312.58,211.05 309.19,209.43 306.95,207.41 304.34,204.59 301.37,200.96 298.03,196.52 282.50,207.81 283.36,209.61 283.26,210.24 282.81,210.69 282.01,210.96 280.85,211.05 280.85,230.25 282.81,230.60 283.26,231.05 283.36,231.68 283.11,232.49 282.50,233.48 298.03,244.77 301.37,240.33 304.34,236.70 306.95,233.88 309.19,231.86 311.07,230.65">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111000011000000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111000011000000" cont="0"/>
        <request index="3"  response="0000000000000000" foes="1111000011000000" cont="0"/>
        <request index="4"  response="0000111000000000" foes="1000111011000000" cont="1"/>
        <request index="5"  response="0000111000000000" foes="0000111000000000" cont="0"/>
        <request index="6"  response="0000111000011110" foes="1000111000011110" cont="0"/>
        <request index="7"  response="0101111000011110" foes="0101111000011110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1100000011110000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1100000011110000" cont="0"/>
        <request index="11" response="0000000000000000" foes="1100000011110000" cont="0"/>
        <request index="12" response="0000000000001110" foes="1100000010001110" cont="1"/>
        <request index="13" response="0000000000001110" foes="0000000000001110" cont="0"/>
        <request index="14" response="0001111000001110" foes="0001111010001110" cont="0"/>
        <request index="15" response="0001111001011110" foes="0001111001011110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="223.54" y="330.97" incLanes="C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A1B2_0 A1B2_1 A1B2_2 B3B2_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_1_2 :B2_16_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_9_2 :B2_17_0 :B2_13_0 :B2_14_0 :B2_15_0" shape="217.16,342.39 235.42,336.46 235.90,332.73 237.13,329.97 239.01,326.62 241.54,322.67 244.73,318.13 229.20,306.85 227.75,308.22 227.12,308.32 226.56,308.03 226.05,307.35 225.61,306.28 207.35,312.21 207.61,314.19 207.33,314.76 206.76,315.04 205.91,315.05 204.78,314.78 198.85,333.04 204.10,334.84 208.47,336.54 211.96,338.15 214.57,339.66 216.30,341.07">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111000011000000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111000011000000" cont="0"/>
        <request index="3"  response="0000000000000000" foes="1111000011000000" cont="0"/>
        <request index="4"  response="0000111000000000" foes="1000111011000000" cont="1"/>
        <request index="5"  response="0000111000000000" foes="0000111000000000" cont="0"/>
        <request index="6"  response="0000111000011110" foes="1000111000011110" cont="0"/>
        <request index="7"  response="0101111000011110" foes="0101111000011110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1100000011110000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1100000011110000" cont="0"/>
        <request index="11" response="0000000000000000" foes="1100000011110000" cont="0"/>
        <request index="12" response="0000000000001110" foes="1100000010001110" cont="1"/>
        <request index="13" response="0000000000001110" foes="0000000000001110" cont="0"/>
        <request index="14" response="0001111000001110" foes="0001111010001110" cont="0"/>
        <request index="15" response="0001111001011110" foes="0001111001011110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="93.85" y="288.83" incLanes="B2B3_0 B2B3_1 B2B3_2 A1B3_0 A1B3_1 A1B3_2 B4B3_0 B4B3_1 B4B3_2 C3B3_0 C3B3_1 C3B3_2" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_4_2 :B3_16_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_12_1 :B3_12_2 :B3_17_0" shape="112.60,305.02 118.54,286.76 116.78,285.81 116.49,285.24 116.59,284.61 117.08,283.92 117.97,283.17 106.68,267.64 104.88,268.50 104.25,268.40 103.81,267.95 103.54,267.14 103.45,265.99 84.25,265.99 84.16,271.54 83.89,276.22 83.44,280.04 82.81,282.99 82.00,285.07 81.01,286.29 92.30,301.82 95.99,301.13 98.99,301.44 102.76,302.20 107.30,303.39">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111000001110000" foes="1111010001110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="0"/>
        <request index="3"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111000000000000" foes="0111011000000100" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="0111000011110000" foes="0111000011110100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="0"/>
        <request index="11" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000000001110000" foes="0000010001110110" cont="1"/>
    </junction>
    <junction id="B4" type="priority" x="93.85" y="152.46" incLanes="B3B4_0 B3B4_1 B3B4_2 A1B4_0 A1B4_1 A1B4_2 B5B4_0 B5B4_1 B5B4_2 C4B4_0 C4B4_1 C4B4_2" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_4_1 :B4_4_2 :B4_16_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_12_0 :B4_12_1 :B4_12_2 :B4_17_0" shape="84.25,175.30 103.45,175.30 103.81,173.34 104.25,172.89 104.88,172.79 105.69,173.05 106.68,173.65 117.97,158.12 116.59,156.68 116.49,156.05 116.78,155.48 117.46,154.98 118.54,154.53 112.60,136.27 107.30,137.90 102.76,139.09 98.99,139.85 95.99,140.16 93.76,140.03 92.30,139.47 81.01,155.00 82.81,158.30 83.44,161.25 83.89,165.07 84.16,169.75">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111000001110000" foes="1111010001110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="0"/>
        <request index="3"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111000000000000" foes="0111011000000100" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="0111000011110000" foes="0111000011110100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="0"/>
        <request index="11" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000000001110000" foes="0000010001110110" cont="1"/>
    </junction>
    <junction id="B5" type="priority" x="223.54" y="110.32" incLanes="B1B5_0 B1B5_1 B1B5_2 C5B5_0 C5B5_1 C5B5_2 B4B5_0 B4B5_1 B4B5_2 A1B5_0 A1B5_1 A1B5_2" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_4_1 :B5_4_2 :B5_16_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0 :B5_12_0 :B5_12_1 :B5_12_2 :B5_17_0" shape="229.20,134.44 244.73,123.16 241.54,118.62 239.01,114.67 237.13,111.32 235.90,108.56 235.33,106.40 235.42,104.83 217.16,98.90 214.57,101.63 211.96,103.14 208.47,104.75 204.10,106.45 198.85,108.25 204.78,126.51 206.76,126.25 207.33,126.53 207.61,127.10 207.62,127.95 207.35,129.08 225.61,135.01 226.56,133.26 227.12,132.97 227.75,133.07 228.44,133.56">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111000001110000" foes="1111010001110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="0"/>
        <request index="3"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111000000000000" foes="0111011000000100" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="0111000011110000" foes="0111000011110100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="0"/>
        <request index="11" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000000001110000" foes="0000010001110110" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="419.69" y="220.65" incLanes="C5C1_0 C5C1_1 C5C1_2 B1C1_0 B1C1_1 B1C1_2 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_0_1 :C1_11_0 :C1_12_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_8_1 :C1_8_2" shape="414.03,196.52 398.50,207.81 399.36,209.61 399.26,210.24 398.81,210.69 398.01,210.96 396.85,211.05 396.85,230.25 398.81,230.60 399.26,231.05 399.36,231.68 399.11,232.49 398.50,233.48 414.03,244.77 418.90,236.73 421.82,228.69 422.80,220.65 421.82,212.60 418.90,204.56">
        <request index="0"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="1"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="2"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="3"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="4"  response="11100000000" foes="11100000000" cont="0"/>
        <request index="5"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="6"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00001111100" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="259.38" y="441.29" incLanes="C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_0_1 :C2_11_0 :C2_12_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_8_1 :C2_8_2" shape="280.58,428.45 265.04,417.17 263.60,418.54 262.97,418.64 262.40,418.35 261.90,417.67 261.46,416.60 243.20,422.53 243.46,424.51 243.17,425.08 242.60,425.37 241.76,425.37 240.63,425.10 234.69,443.36 243.85,445.51 252.40,445.80 260.34,444.24 267.69,440.83 274.43,435.57">
        <request index="0"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="1"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="2"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="3"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="4"  response="11100000000" foes="11100000000" cont="0"/>
        <request index="5"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="6"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00001111100" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="0.00" y="357.01" incLanes="C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 C4C3_0 C4C3_1 C4C3_2" intLanes=":C3_0_0 :C3_0_1 :C3_11_0 :C3_12_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_8_1 :C3_8_2" shape="18.76,373.20 24.69,354.94 22.94,353.99 22.65,353.42 22.75,352.80 23.24,352.10 24.12,351.35 12.84,335.82 11.04,336.68 10.41,336.58 9.96,336.13 9.69,335.33 9.60,334.17 -9.60,334.17 -8.81,343.54 -6.45,351.76 -2.51,358.84 3.00,364.77 10.09,369.56">
        <request index="0"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="1"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="2"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="3"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="4"  response="11100000000" foes="11100000000" cont="0"/>
        <request index="5"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="6"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00001111100" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="0.00" y="84.28" incLanes="C3C4_0 C3C4_1 C3C4_2 B4C4_0 B4C4_1 B4C4_2 C5C4_0 C5C4_1 C5C4_2" intLanes=":C4_0_0 :C4_0_1 :C4_11_0 :C4_12_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_8_1 :C4_8_2" shape="-9.60,107.12 9.60,107.12 9.96,105.16 10.41,104.71 11.04,104.61 11.85,104.86 12.84,105.47 24.12,89.94 22.75,88.49 22.65,87.87 22.94,87.30 23.62,86.79 24.69,86.35 18.76,68.09 10.09,71.73 3.00,76.52 -2.51,82.45 -6.45,89.53 -8.81,97.75">
        <request index="0"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="1"  response="00000000000" foes="00001100000" cont="0"/>
        <request index="2"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="3"  response="11100000000" foes="11101100000" cont="1"/>
        <request index="4"  response="11100000000" foes="11100000000" cont="0"/>
        <request index="5"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="6"  response="11100001111" foes="11100001111" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00001111100" cont="0"/>
    </junction>
    <junction id="C5" type="priority" x="259.38" y="0.00" incLanes="C1C5_0 C1C5_1 C1C5_2 C4C5_0 C4C5_1 C4C5_2 B5C5_0 B5C5_1 B5C5_2" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_1_2 :C5_4_0 :C5_4_1 :C5_11_0 :C5_12_0 :C5_8_0 :C5_9_0 :C5_9_1" shape="265.04,24.12 280.58,12.84 274.43,5.72 267.69,0.46 260.34,-2.95 252.40,-4.51 243.85,-4.22 234.69,-2.07 240.63,16.19 242.60,15.92 243.17,16.21 243.46,16.78 243.47,17.63 243.20,18.76 261.46,24.69 262.40,22.94 262.97,22.65 263.60,22.75 264.29,23.24">
        <request index="0"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="1"  response="00000000000" foes="11111000000" cont="0"/>
        <request index="2"  response="00000000000" foes="11111000000" cont="0"/>
        <request index="3"  response="00000000000" foes="11111000000" cont="0"/>
        <request index="4"  response="00000000000" foes="11000000000" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000000" cont="0"/>
        <request index="6"  response="00000001110" foes="11000001110" cont="1"/>
        <request index="7"  response="00000001110" foes="11000001110" cont="1"/>
        <request index="8"  response="00000001110" foes="00000001110" cont="0"/>
        <request index="9"  response="00011111110" foes="00011111110" cont="0"/>
        <request index="10" response="00011111110" foes="00011111110" cont="0"/>
    </junction>

    <junction id=":B1_16_0" type="internal" x="309.49" y="221.52" incLanes=":B1_4_0 A1B1_0 A1B1_1 A1B1_2" intLanes=":B1_6_0 :B1_7_0 :B1_9_0 :B1_9_1 :B1_9_2 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="284.18" y="219.77" incLanes=":B1_12_0 C1B1_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_1_2 :B1_7_0 :B1_14_0 :B1_15_0"/>
    <junction id=":B2_16_0" type="internal" x="224.50" y="336.75" incLanes=":B2_4_0 A1B2_0 A1B2_1 A1B2_2" intLanes=":B2_6_0 :B2_7_0 :B2_9_0 :B2_9_1 :B2_9_2 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="218.34" y="312.14" incLanes=":B2_12_0 C2B2_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_1_2 :B2_7_0 :B2_14_0 :B2_15_0"/>
    <junction id=":B3_16_0" type="internal" x="110.15" y="278.07" incLanes=":B3_7_0 C3B3_0 C3B3_1 C3B3_2" intLanes=":B3_2_0 :B3_9_0 :B3_10_0 :B3_12_0 :B3_12_1 :B3_12_2"/>
    <junction id=":B3_17_0" type="internal" x="88.64" y="291.53" incLanes=":B3_15_0 A1B3_0 A1B3_1 A1B3_2" intLanes=":B3_1_0 :B3_2_0 :B3_4_0 :B3_4_1 :B3_4_2 :B3_10_0"/>
    <junction id=":B4_16_0" type="internal" x="109.11" y="164.64" incLanes=":B4_7_0 C4B4_0 C4B4_1 C4B4_2" intLanes=":B4_2_0 :B4_9_0 :B4_10_0 :B4_12_0 :B4_12_1 :B4_12_2"/>
    <junction id=":B4_17_0" type="internal" x="89.67" y="148.35" incLanes=":B4_15_0 A1B4_0 A1B4_1 A1B4_2" intLanes=":B4_1_0 :B4_2_0 :B4_4_0 :B4_4_1 :B4_4_2 :B4_10_0"/>
    <junction id=":B5_16_0" type="internal" x="226.16" y="105.08" incLanes=":B5_7_0 A1B5_0 A1B5_1 A1B5_2" intLanes=":B5_2_0 :B5_9_0 :B5_10_0 :B5_12_0 :B5_12_1 :B5_12_2"/>
    <junction id=":B5_17_0" type="internal" x="216.67" y="128.61" incLanes=":B5_15_0 C5B5_0 C5B5_1 C5B5_2" intLanes=":B5_1_0 :B5_2_0 :B5_4_0 :B5_4_1 :B5_4_2 :B5_10_0"/>
    <junction id=":C1_11_0" type="internal" x="411.53" y="209.86" incLanes=":C1_2_0 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_8_0 :C1_8_1 :C1_8_2"/>
    <junction id=":C1_12_0" type="internal" x="410.82" y="208.63" incLanes=":C1_2_1 C2C1_0 C2C1_1 C2C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_8_0 :C1_8_1 :C1_8_2"/>
    <junction id=":C2_11_0" type="internal" x="267.11" y="430.19" incLanes=":C2_2_0 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_8_0 :C2_8_1 :C2_8_2"/>
    <junction id=":C2_12_0" type="internal" x="268.07" y="429.14" incLanes=":C2_2_1 C3C2_0 C3C2_1 C3C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_8_0 :C2_8_1 :C2_8_2"/>
    <junction id=":C3_11_0" type="internal" x="12.94" y="360.93" incLanes=":C3_2_0 C4C3_0 C4C3_1 C4C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_8_0 :C3_8_1 :C3_8_2"/>
    <junction id=":C3_12_0" type="internal" x="14.24" y="361.52" incLanes=":C3_2_1 C4C3_0 C4C3_1 C4C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_8_0 :C3_8_1 :C3_8_2"/>
    <junction id=":C4_11_0" type="internal" x="0.27" y="97.80" incLanes=":C4_2_0 C5C4_0 C5C4_1 C5C4_2" intLanes=":C4_5_0 :C4_5_1 :C4_8_0 :C4_8_1 :C4_8_2"/>
    <junction id=":C4_12_0" type="internal" x="0.11" y="99.22" incLanes=":C4_2_1 C5C4_0 C5C4_1 C5C4_2" intLanes=":C4_5_0 :C4_5_1 :C4_8_0 :C4_8_1 :C4_8_2"/>
    <junction id=":C5_11_0" type="internal" x="246.61" y="4.43" incLanes=":C5_6_0 C1C5_0 C1C5_1 C1C5_2" intLanes=":C5_1_0 :C5_1_1 :C5_1_2 :C5_9_0 :C5_9_1"/>
    <junction id=":C5_12_0" type="internal" x="245.21" y="4.72" incLanes=":C5_6_1 C1C5_0 C1C5_1 C1C5_2" intLanes=":C5_1_0 :C5_1_1 :C5_1_2 :C5_9_0 :C5_9_1"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_9_1" dir="s" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_9_2" dir="s" state="M"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_12_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_9_1" dir="s" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="2" toLane="2" via=":B2_9_2" dir="s" state="M"/>
    <connection from="A1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_12_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="s" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_1" dir="s" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="2" toLane="2" via=":B3_4_2" dir="s" state="M"/>
    <connection from="A1B3" to="B3B4" fromLane="2" toLane="2" via=":B3_7_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" dir="s" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_4_1" dir="s" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="2" toLane="2" via=":B4_4_2" dir="s" state="M"/>
    <connection from="A1B4" to="B4B5" fromLane="2" toLane="2" via=":B4_7_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_11_0" dir="r" state="M"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_12_0" dir="s" state="M"/>
    <connection from="A1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_12_1" dir="s" state="M"/>
    <connection from="A1B5" to="B5C5" fromLane="2" toLane="2" via=":B5_12_2" dir="s" state="M"/>
    <connection from="A1B5" to="B5B1" fromLane="2" toLane="2" via=":B5_15_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_6_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="1" via=":A1_7_0" dir="R" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="2" via=":A1_7_1" dir="R" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_9_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="2" toLane="2" via=":A1_9_1" dir="s" state="M"/>
    <connection from="B1A1" to="A1B5" fromLane="2" toLane="2" via=":A1_11_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_6_0" dir="L" state="m"/>
    <connection from="B1B2" to="B2A1" fromLane="2" toLane="2" via=":B2_7_0" dir="l" state="m"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="m"/>
    <connection from="B1B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_0" dir="R" state="m"/>
    <connection from="B1B5" to="B5C5" fromLane="2" toLane="2" via=":B5_2_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C5" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_5_1" dir="l" state="m"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="1" via=":A1_1_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="2" via=":A1_1_1" dir="R" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_3_0" dir="s" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="2" toLane="2" via=":A1_3_1" dir="s" state="M"/>
    <connection from="B2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_5_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_13_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1B5" fromLane="1" toLane="1" via=":B1_14_0" dir="R" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_15_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" dir="L" state="m"/>
    <connection from="B2B3" to="B3A1" fromLane="2" toLane="2" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_5_1" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_24_0" dir="r" state="M"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="1" via=":A1_25_0" dir="R" state="M"/>
    <connection from="B3A1" to="A1B5" fromLane="1" toLane="2" via=":A1_25_1" dir="R" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_27_0" dir="s" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="2" toLane="2" via=":A1_27_1" dir="s" state="M"/>
    <connection from="B3A1" to="A1B2" fromLane="2" toLane="2" via=":A1_29_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_13_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_14_0" dir="R" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_15_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_0" dir="L" state="m"/>
    <connection from="B3B4" to="B4A1" fromLane="2" toLane="2" via=":B4_2_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_5_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="2" via=":C3_5_1" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_18_0" dir="r" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="1" via=":A1_19_0" dir="R" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="2" via=":A1_19_1" dir="R" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_21_0" dir="s" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="2" toLane="2" via=":A1_21_1" dir="s" state="M"/>
    <connection from="B4A1" to="A1B3" fromLane="2" toLane="2" via=":A1_23_0" dir="l" state="M"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_9_0" dir="R" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="2" toLane="2" via=":B3_10_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_8_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5B1" fromLane="1" toLane="1" via=":B5_9_0" dir="L" state="m"/>
    <connection from="B4B5" to="B5A1" fromLane="2" toLane="2" via=":B5_10_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_4_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_5_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="2" toLane="2" via=":C4_5_1" dir="l" state="m"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="1" via=":A1_13_0" dir="R" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="2" via=":A1_13_1" dir="R" state="M"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_15_0" dir="s" state="M"/>
    <connection from="B5A1" to="A1B3" fromLane="2" toLane="2" via=":A1_15_1" dir="s" state="M"/>
    <connection from="B5A1" to="A1B4" fromLane="2" toLane="2" via=":A1_17_0" dir="l" state="M"/>
    <connection from="B5B1" to="B1C1" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="m"/>
    <connection from="B5B1" to="B1B2" fromLane="1" toLane="1" via=":B1_6_0" dir="L" state="m"/>
    <connection from="B5B1" to="B1A1" fromLane="2" toLane="2" via=":B1_7_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_8_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_9_0" dir="R" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="2" toLane="2" via=":B4_10_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_8_0" dir="r" state="m"/>
    <connection from="B5C5" to="C5C1" fromLane="1" toLane="1" via=":C5_9_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C1" fromLane="2" toLane="2" via=":C5_9_1" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_1_2" dir="s" state="M"/>
    <connection from="C1B1" to="B1B5" fromLane="2" toLane="2" via=":B1_4_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="L" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_0_1" dir="L" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="1" via=":C2_2_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_2_1" dir="l" state="m"/>
    <connection from="C1C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="M"/>
    <connection from="C1C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" dir="R" state="M"/>
    <connection from="C1C5" to="C5C4" fromLane="1" toLane="1" via=":C5_1_1" dir="R" state="M"/>
    <connection from="C1C5" to="C5C4" fromLane="2" toLane="2" via=":C5_1_2" dir="R" state="M"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="2" toLane="2" via=":B2_1_2" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_4_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_7_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C5" fromLane="0" toLane="0" via=":C1_8_0" dir="R" state="M"/>
    <connection from="C2C1" to="C1C5" fromLane="1" toLane="1" via=":C1_8_1" dir="R" state="M"/>
    <connection from="C2C1" to="C1C5" fromLane="2" toLane="2" via=":C1_8_2" dir="R" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" dir="L" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_0_1" dir="L" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="1" via=":C3_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_2_1" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" dir="r" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_12_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_12_1" dir="s" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="2" toLane="2" via=":B3_12_2" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_15_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_7_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_8_0" dir="R" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_1" dir="R" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_8_2" dir="R" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_0_0" dir="L" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_0_1" dir="L" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="1" via=":C4_2_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="2" via=":C4_2_1" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_11_0" dir="r" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_12_0" dir="s" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_12_1" dir="s" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="2" toLane="2" via=":B4_12_2" dir="s" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="2" toLane="2" via=":B4_15_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_8_0" dir="R" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_8_1" dir="R" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="2" toLane="2" via=":C3_8_2" dir="R" state="M"/>
    <connection from="C4C5" to="C5C1" fromLane="0" toLane="0" via=":C5_4_0" dir="L" state="M"/>
    <connection from="C4C5" to="C5C1" fromLane="1" toLane="1" via=":C5_4_1" dir="L" state="M"/>
    <connection from="C4C5" to="C5B5" fromLane="2" toLane="1" via=":C5_6_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="2" toLane="2" via=":C5_6_1" dir="l" state="m"/>
    <connection from="C5B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" dir="r" state="M"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_4_0" dir="s" state="M"/>
    <connection from="C5B5" to="B5A1" fromLane="1" toLane="1" via=":B5_4_1" dir="s" state="M"/>
    <connection from="C5B5" to="B5A1" fromLane="2" toLane="2" via=":B5_4_2" dir="s" state="M"/>
    <connection from="C5B5" to="B5B4" fromLane="2" toLane="2" via=":B5_7_0" dir="l" state="m"/>
    <connection from="C5C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="L" state="M"/>
    <connection from="C5C1" to="C1C2" fromLane="1" toLane="1" via=":C1_0_1" dir="L" state="M"/>
    <connection from="C5C1" to="C1B1" fromLane="2" toLane="1" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C5C1" to="C1B1" fromLane="2" toLane="2" via=":C1_2_1" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" dir="r" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_8_0" dir="R" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_8_1" dir="R" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="2" toLane="2" via=":C4_8_2" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":A1_3" to="A1B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_7" to="A1B3" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_13" to="A1B2" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_17" to="A1B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_18" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":A1_21" to="A1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_21" to="A1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_23" to="A1B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_24" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_25" to="A1B5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_25" to="A1B5" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":A1_27" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_27" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_29" to="A1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_4" to="B1B5" fromLane="0" toLane="2" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1B5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_8" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_12" to="B1B2" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_14" to="B1B5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B1_15" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="2" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_7" to="B2A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_12" to="B2B3" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_13" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_15" to="B2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="2" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_12" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_12" to="B3A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_12" to="B3A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="2" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B5" fromLane="0" toLane="2" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4B5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_11" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_12" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_12" to="B4A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_12" to="B4A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="2" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="2" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_9" to="B5B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B5_10" to="B5A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B5_11" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_12" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_12" to="B5C5" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B5_15" to="B5B1" fromLane="0" toLane="2" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C1_2" to="C1B1" fromLane="0" toLane="1" via=":C1_11_0" dir="l" state="m"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_2" to="C1B1" fromLane="1" toLane="2" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_8" to="C1C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_8" to="C1C5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C1_8" to="C1C5" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C2_2" to="C2B2" fromLane="0" toLane="1" via=":C2_11_0" dir="l" state="m"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_2" to="C2B2" fromLane="1" toLane="2" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_11_0" dir="l" state="m"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="1" toLane="2" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C4_0" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_0" to="C4C5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_11_0" dir="l" state="m"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="1" toLane="2" via=":C4_12_0" dir="l" state="m"/>
    <connection from=":C4_12" to="C4B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="2" toLane="2" dir="R" state="M"/>
    <connection from=":C5_4" to="C5C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_4" to="C5C1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C5_6" to="C5B5" fromLane="0" toLane="1" via=":C5_11_0" dir="l" state="m"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_6" to="C5B5" fromLane="1" toLane="2" via=":C5_12_0" dir="l" state="m"/>
    <connection from=":C5_12" to="C5B5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C5_8" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_9" to="C5C1" fromLane="1" toLane="2" dir="l" state="M"/>

</net>
