<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="303.00,262.41" convBoundary="0.00,0.00,606.00,524.81" origBoundary="-303.00,-262.41,303.00,262.41" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="306.30,277.12 304.65,274.98 303.00,274.26 301.35,274.98 299.70,277.12"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="12.42" length="21.45" width="3.00" shape="306.30,277.12 302.98,272.65 298.93,269.46 294.14,267.54 288.61,266.91"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="14.00" length="28.78" width="3.00" shape="306.30,277.12 291.91,252.19"/>
        <lane id=":A1_2_1" index="1" speed="14.00" length="28.78" width="3.00" shape="308.90,275.62 294.50,250.69"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="14.00" length="27.75" width="3.00" shape="308.90,275.62 306.04,269.01 305.08,262.41 306.04,255.80 308.90,249.19"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="7.84" length="19.09" width="3.00" shape="308.90,275.62 308.23,271.25 309.96,266.42 313.28,262.52 317.39,260.91"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="5.58" length="9.00" width="3.00" shape="317.39,266.91 314.71,267.26 313.27,268.33 313.06,270.12 314.09,272.62"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="12.42" length="21.45" width="3.00" shape="317.39,266.91 311.86,267.54 307.07,269.46 303.02,272.65 299.70,277.12"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="14.00" length="28.78" width="3.00" shape="317.39,266.91 288.61,266.91"/>
        <lane id=":A1_8_1" index="1" speed="14.00" length="28.78" width="3.00" shape="317.39,263.91 288.61,263.91"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="14.00" length="27.75" width="3.00" shape="317.39,263.91 310.24,263.08 304.04,260.60 298.80,256.47 294.50,250.69"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="7.84" length="19.09" width="3.00" shape="317.39,263.91 313.28,262.30 309.96,258.39 308.23,253.56 308.90,249.19"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.58" length="9.00" width="3.00" shape="314.09,252.19 313.06,254.69 313.27,256.48 314.71,257.55 317.39,257.91"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="12.42" length="21.45" width="3.00" shape="314.09,252.19 311.88,257.30 311.14,262.41 311.88,267.51 314.09,272.62"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="14.00" length="28.78" width="3.00" shape="314.09,252.19 299.70,277.12"/>
        <lane id=":A1_14_1" index="1" speed="14.00" length="28.78" width="3.00" shape="311.50,250.69 297.10,275.62"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="14.00" length="27.75" width="3.00" shape="311.50,250.69 307.20,256.47 301.96,260.60 295.76,263.08 288.61,263.91"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="7.84" length="19.09" width="3.00" shape="311.50,250.69 308.04,253.45 303.00,254.37 297.96,253.45 294.50,250.69"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="5.58" length="9.00" width="3.00" shape="299.70,247.69 301.35,249.83 303.00,250.55 304.65,249.83 306.30,247.69"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="12.42" length="21.45" width="3.00" shape="299.70,247.69 303.02,252.16 307.07,255.35 311.86,257.27 317.39,257.91"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="14.00" length="28.78" width="3.00" shape="299.70,247.69 314.09,272.62"/>
        <lane id=":A1_20_1" index="1" speed="14.00" length="28.78" width="3.00" shape="297.10,249.19 311.50,274.12"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="14.00" length="27.75" width="3.00" shape="297.10,249.19 299.96,255.80 300.92,262.41 299.96,269.01 297.10,275.62"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="7.84" length="19.09" width="3.00" shape="297.10,249.19 297.77,253.56 296.04,258.39 292.72,262.30 288.61,263.91"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="5.58" length="9.00" width="3.00" shape="288.61,257.91 291.29,257.55 292.73,256.48 292.94,254.69 291.91,252.19"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="12.42" length="21.45" width="3.00" shape="288.61,257.91 294.14,257.27 298.93,255.35 302.98,252.16 306.30,247.69"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="14.00" length="28.78" width="3.00" shape="288.61,257.91 317.39,257.91"/>
        <lane id=":A1_26_1" index="1" speed="14.00" length="28.78" width="3.00" shape="288.61,260.91 317.39,260.91"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="14.00" length="27.75" width="3.00" shape="288.61,260.91 295.76,261.73 301.96,264.21 307.20,268.34 311.50,274.12"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="7.84" length="19.09" width="3.00" shape="288.61,260.91 292.72,262.52 296.04,266.42 297.77,271.25 297.10,275.62"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="5.58" length="9.00" width="3.00" shape="291.91,272.62 292.94,270.12 292.73,268.33 291.29,267.26 288.61,266.91"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" speed="12.42" length="21.45" width="3.00" shape="291.91,272.62 294.12,267.51 294.86,262.41 294.12,257.30 291.91,252.19"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" speed="14.00" length="28.78" width="3.00" shape="291.91,272.62 306.30,247.69"/>
        <lane id=":A1_32_1" index="1" speed="14.00" length="28.78" width="3.00" shape="294.50,274.12 308.90,249.19"/>
    </edge>
    <edge id=":A1_34" function="internal">
        <lane id=":A1_34_0" index="0" speed="14.00" length="27.75" width="3.00" shape="294.50,274.12 298.80,268.34 304.04,264.21 310.24,261.73 317.39,260.91"/>
    </edge>
    <edge id=":A1_35" function="internal">
        <lane id=":A1_35_0" index="0" speed="7.84" length="19.09" width="3.00" shape="294.50,274.12 297.96,271.36 303.00,270.44 308.04,271.36 311.50,274.12"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="411.46,266.91 408.97,267.54 406.34,269.46 403.59,272.65 400.70,277.12"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="14.00" length="21.86" width="3.00" shape="411.46,266.91 389.61,266.91"/>
        <lane id=":B1_1_1" index="1" speed="14.00" length="21.86" width="3.00" shape="411.46,263.91 389.61,263.91"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="12.47" length="3.14" width="3.00" shape="411.46,263.91 408.38,263.29"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="12.47" length="18.46" width="3.00" shape="408.38,263.29 407.34,263.08 403.31,260.60 399.36,256.47 395.50,250.69"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="10.57" length="15.36" width="3.00" shape="400.70,247.69 403.59,252.16 406.34,255.35 408.97,257.27 411.46,257.91"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="14.00" length="27.75" width="3.00" shape="398.10,249.19 400.96,255.80 401.92,262.41 400.96,269.01 398.10,275.62"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="8.59" length="8.26" width="3.00" shape="398.10,249.19 400.76,255.63 400.61,256.92"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="8.59" length="14.92" width="3.00" shape="400.61,256.92 400.23,260.23 396.51,262.99 389.61,263.91"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="389.61,257.91 392.29,257.55 393.73,256.48 393.94,254.69 392.91,252.19"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="14.00" length="21.86" width="3.00" shape="389.61,257.91 411.46,257.91"/>
        <lane id=":B1_8_1" index="1" speed="14.00" length="21.86" width="3.00" shape="389.61,260.91 411.46,260.91"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="8.59" length="4.60" width="3.00" shape="389.61,260.91 394.17,261.51"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="8.59" length="18.58" width="3.00" shape="394.17,261.51 396.51,261.83 400.23,264.58 400.76,269.18 398.10,275.62"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="5.58" length="9.00" width="3.00" shape="392.91,272.62 393.94,270.12 393.73,268.33 392.29,267.26 389.61,266.91"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="12.42" length="21.45" width="3.00" shape="392.91,272.62 395.12,267.51 395.86,262.41 395.12,257.30 392.91,252.19"/>
        <lane id=":B1_12_1" index="1" speed="13.28" length="24.60" width="3.00" shape="395.50,274.12 398.04,268.26 398.89,262.41 398.04,256.55 395.50,250.69"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="12.47" length="3.32" width="3.00" shape="395.50,274.12 397.35,271.35"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="12.47" length="18.27" width="3.00" shape="397.35,271.35 399.36,268.34 403.31,264.21 407.34,261.73 411.46,260.91"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="353.33,358.59 351.53,356.74 348.56,355.43 344.42,354.64 339.11,354.37"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="14.00" length="21.86" width="3.00" shape="353.33,358.59 342.41,339.66"/>
        <lane id=":B2_1_1" index="1" speed="14.00" length="21.86" width="3.00" shape="355.93,357.09 345.00,338.16"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="12.47" length="3.14" width="3.00" shape="355.93,357.09 354.93,354.11"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="12.47" length="18.46" width="3.00" shape="354.93,354.11 354.59,353.11 354.72,348.37 356.32,342.89 359.40,336.66"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="10.57" length="15.36" width="3.00" shape="364.59,339.66 362.17,344.39 360.78,348.37 360.43,351.61 361.13,354.09"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="14.00" length="27.75" width="3.00" shape="362.00,338.16 357.70,343.94 352.46,348.07 346.26,350.55 339.11,351.37"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="8.59" length="8.26" width="3.00" shape="362.00,338.16 357.75,343.68 356.56,344.19"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="8.59" length="14.92" width="3.00" shape="356.56,344.19 353.50,345.52 349.25,343.68 345.00,338.16"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="350.20,335.16 351.85,337.30 353.50,338.02 355.15,337.30 356.80,335.16"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="14.00" length="21.86" width="3.00" shape="350.20,335.16 361.13,354.09"/>
        <lane id=":B2_8_1" index="1" speed="14.00" length="21.86" width="3.00" shape="347.60,336.66 358.53,355.59"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="8.59" length="4.60" width="3.00" shape="347.60,336.66 349.36,340.92"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="8.59" length="18.58" width="3.00" shape="349.36,340.92 350.26,343.10 349.73,347.70 346.01,350.45 339.11,351.37"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="5.58" length="9.00" width="3.00" shape="339.11,345.37 341.79,345.02 343.23,343.95 343.44,342.16 342.41,339.66"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="12.42" length="21.45" width="3.00" shape="339.11,345.37 344.64,344.74 349.43,342.82 353.48,339.63 356.80,335.16"/>
        <lane id=":B2_12_1" index="1" speed="13.28" length="24.60" width="3.00" shape="339.11,348.37 345.45,347.64 350.94,345.45 355.59,341.79 359.40,336.66"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="12.47" length="3.32" width="3.00" shape="339.11,348.37 342.42,348.59"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="12.47" length="18.27" width="3.00" shape="342.42,348.59 346.04,348.83 351.59,350.18 355.76,352.43 358.53,355.59"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="266.89,354.37 261.58,354.64 257.44,355.43 254.47,356.74 252.67,358.59"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="14.00" length="27.75" width="3.00" shape="266.89,351.37 259.74,350.55 253.54,348.07 248.30,343.94 244.00,338.16"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="266.89,351.37 259.99,350.45 258.95,349.68"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.59" length="14.92" width="3.00" shape="258.95,349.68 256.27,347.70 255.74,343.10 258.40,336.66"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="263.59,339.66 262.56,342.16 262.77,343.95 264.21,345.02 266.89,345.37"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="14.00" length="21.86" width="3.00" shape="263.59,339.66 252.67,358.59"/>
        <lane id=":B3_4_1" index="1" speed="14.00" length="21.86" width="3.00" shape="261.00,338.16 250.07,357.09"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.59" length="4.60" width="3.00" shape="261.00,338.16 258.19,341.81"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="8.59" length="18.58" width="3.00" shape="258.19,341.81 256.75,343.68 252.50,345.52 248.25,343.68 244.00,338.16"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="249.20,335.16 250.85,337.30 252.50,338.02 254.15,337.30 255.80,335.16"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="12.42" length="21.45" width="3.00" shape="249.20,335.16 252.52,339.63 256.57,342.82 261.36,344.74 266.89,345.37"/>
        <lane id=":B3_8_1" index="1" speed="13.28" length="24.60" width="3.00" shape="246.60,336.66 250.41,341.79 255.06,345.45 260.55,347.64 266.89,348.37"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="12.47" length="3.32" width="3.00" shape="246.60,336.66 248.07,339.64"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="12.47" length="18.27" width="3.00" shape="248.07,339.64 249.68,342.89 251.28,348.37 251.41,353.11 250.07,357.09"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="10.57" length="15.36" width="3.00" shape="244.87,354.09 245.57,351.61 245.22,348.37 243.83,344.39 241.41,339.66"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="14.00" length="21.86" width="3.00" shape="244.87,354.09 255.80,335.16"/>
        <lane id=":B3_12_1" index="1" speed="14.00" length="21.86" width="3.00" shape="247.47,355.59 258.40,336.66"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="12.47" length="3.14" width="3.00" shape="247.47,355.59 249.54,353.23"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="12.47" length="18.46" width="3.00" shape="249.54,353.23 250.24,352.43 254.41,350.18 259.96,348.83 266.89,348.37"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="205.30,277.12 202.41,272.65 199.66,269.46 197.03,267.54 194.54,266.91"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="14.00" length="27.75" width="3.00" shape="207.90,275.62 205.04,269.01 204.08,262.41 205.04,255.80 207.90,249.19"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="207.90,275.62 205.24,269.18 205.39,267.89"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="8.59" length="14.92" width="3.00" shape="205.39,267.89 205.77,264.58 209.49,261.83 216.39,260.91"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="216.39,266.91 213.71,267.26 212.27,268.33 212.06,270.12 213.09,272.62"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="14.00" length="21.86" width="3.00" shape="216.39,266.91 194.54,266.91"/>
        <lane id=":B4_4_1" index="1" speed="14.00" length="21.86" width="3.00" shape="216.39,263.91 194.54,263.91"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="8.59" length="4.60" width="3.00" shape="216.39,263.91 211.83,263.30"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="8.59" length="18.58" width="3.00" shape="211.83,263.30 209.49,262.99 205.77,260.23 205.24,255.63 207.90,249.19"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="213.09,252.19 212.06,254.69 212.27,256.48 213.71,257.55 216.39,257.91"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="12.42" length="21.45" width="3.00" shape="213.09,252.19 210.88,257.30 210.14,262.41 210.88,267.51 213.09,272.62"/>
        <lane id=":B4_8_1" index="1" speed="13.28" length="24.60" width="3.00" shape="210.50,250.69 207.96,256.55 207.11,262.41 207.96,268.26 210.50,274.12"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="12.47" length="3.32" width="3.00" shape="210.50,250.69 208.65,253.46"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="12.47" length="18.27" width="3.00" shape="208.65,253.46 206.64,256.47 202.69,260.60 198.66,263.08 194.54,263.91"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="10.57" length="15.36" width="3.00" shape="194.54,257.91 197.03,257.27 199.66,255.35 202.41,252.16 205.30,247.69"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="14.00" length="21.86" width="3.00" shape="194.54,257.91 216.39,257.91"/>
        <lane id=":B4_12_1" index="1" speed="14.00" length="21.86" width="3.00" shape="194.54,260.91 216.39,260.91"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="12.47" length="3.14" width="3.00" shape="194.54,260.91 197.62,261.52"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="12.47" length="18.46" width="3.00" shape="197.62,261.52 198.66,261.73 202.69,264.21 206.64,268.34 210.50,274.12"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="255.80,189.65 254.15,187.51 252.50,186.79 250.85,187.51 249.20,189.65"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="14.00" length="21.86" width="3.00" shape="255.80,189.65 244.87,170.72"/>
        <lane id=":B5_1_1" index="1" speed="14.00" length="21.86" width="3.00" shape="258.40,188.15 247.47,169.22"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="8.59" length="4.60" width="3.00" shape="258.40,188.15 256.64,183.90"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="8.59" length="18.58" width="3.00" shape="256.64,183.90 255.74,181.71 256.27,177.12 259.99,174.36 266.89,173.44"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="5.58" length="9.00" width="3.00" shape="266.89,179.44 264.21,179.79 262.77,180.87 262.56,182.65 263.59,185.15"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="12.42" length="21.45" width="3.00" shape="266.89,179.44 261.36,180.08 256.57,181.99 252.52,185.18 249.20,189.65"/>
        <lane id=":B5_5_1" index="1" speed="13.28" length="24.60" width="3.00" shape="266.89,176.44 260.55,177.17 255.06,179.37 250.41,183.03 246.60,188.15"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="12.47" length="3.32" width="3.00" shape="266.89,176.44 263.58,176.22"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="12.47" length="18.27" width="3.00" shape="263.58,176.22 259.96,175.99 254.41,174.63 250.24,172.38 247.47,169.22"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="10.57" length="15.36" width="3.00" shape="252.67,166.22 254.47,168.07 257.44,169.38 261.58,170.17 266.89,170.44"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="14.00" length="21.86" width="3.00" shape="252.67,166.22 263.59,185.15"/>
        <lane id=":B5_9_1" index="1" speed="14.00" length="21.86" width="3.00" shape="250.07,167.72 261.00,186.65"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="12.47" length="3.14" width="3.00" shape="250.07,167.72 251.07,170.70"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" speed="12.47" length="18.46" width="3.00" shape="251.07,170.70 251.41,171.71 251.28,176.44 249.68,181.92 246.60,188.15"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="10.57" length="15.36" width="3.00" shape="241.41,185.15 243.83,180.42 245.22,176.44 245.57,173.21 244.87,170.72"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="14.00" length="27.75" width="3.00" shape="244.00,186.65 248.30,180.87 253.54,176.74 259.74,174.26 266.89,173.44"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="8.59" length="8.26" width="3.00" shape="244.00,186.65 248.25,181.13 249.44,180.62"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" speed="8.59" length="14.92" width="3.00" shape="249.44,180.62 252.50,179.29 256.75,181.13 261.00,186.65"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="356.80,189.65 355.15,187.51 353.50,186.79 351.85,187.51 350.20,189.65"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="12.42" length="21.45" width="3.00" shape="356.80,189.65 353.48,185.18 349.43,181.99 344.64,180.08 339.11,179.44"/>
        <lane id=":B6_1_1" index="1" speed="13.28" length="24.60" width="3.00" shape="359.40,188.15 355.59,183.03 350.94,179.37 345.45,177.17 339.11,176.44"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="12.47" length="3.32" width="3.00" shape="359.40,188.15 357.93,185.17"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="12.47" length="18.27" width="3.00" shape="357.93,185.17 356.32,181.92 354.72,176.44 354.59,171.71 355.93,167.72"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="10.57" length="15.36" width="3.00" shape="361.13,170.72 360.43,173.21 360.78,176.44 362.17,180.42 364.59,185.15"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="14.00" length="21.86" width="3.00" shape="361.13,170.72 350.20,189.65"/>
        <lane id=":B6_5_1" index="1" speed="14.00" length="21.86" width="3.00" shape="358.53,169.22 347.60,188.15"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="12.47" length="3.14" width="3.00" shape="358.53,169.22 356.46,171.58"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" speed="12.47" length="18.46" width="3.00" shape="356.46,171.58 355.76,172.38 351.59,174.63 346.04,175.99 339.11,176.44"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="10.57" length="15.36" width="3.00" shape="339.11,170.44 344.42,170.17 348.56,169.38 351.53,168.07 353.33,166.22"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="14.00" length="27.75" width="3.00" shape="339.11,173.44 346.26,174.26 352.46,176.74 357.70,180.87 362.00,186.65"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="8.59" length="8.26" width="3.00" shape="339.11,173.44 346.01,174.36 347.05,175.13"/>
    </edge>
    <edge id=":B6_17" function="internal">
        <lane id=":B6_17_0" index="0" speed="8.59" length="14.92" width="3.00" shape="347.05,175.13 349.73,177.12 350.26,181.71 347.60,188.15"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="5.58" length="9.00" width="3.00" shape="342.41,185.15 343.44,182.65 343.23,180.87 341.79,179.79 339.11,179.44"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="14.00" length="21.86" width="3.00" shape="342.41,185.15 353.33,166.22"/>
        <lane id=":B6_12_1" index="1" speed="14.00" length="21.86" width="3.00" shape="345.00,186.65 355.93,167.72"/>
    </edge>
    <edge id=":B6_14" function="internal">
        <lane id=":B6_14_0" index="0" speed="8.59" length="4.60" width="3.00" shape="345.00,186.65 347.81,183.00"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" speed="8.59" length="18.58" width="3.00" shape="347.81,183.00 349.25,181.13 353.50,179.29 357.75,181.13 362.00,186.65"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="512.46,266.91 509.97,267.54 507.34,269.46 504.59,272.65 501.70,277.12"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="14.00" length="21.86" width="3.00" shape="512.46,266.91 490.61,266.91"/>
        <lane id=":C1_1_1" index="1" speed="14.00" length="21.86" width="3.00" shape="512.46,263.91 490.61,263.91"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="12.47" length="3.14" width="3.00" shape="512.46,263.91 509.38,263.29"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="12.47" length="18.46" width="3.00" shape="509.38,263.29 508.34,263.08 504.31,260.60 500.36,256.47 496.50,250.69"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="10.57" length="15.36" width="3.00" shape="501.70,247.69 504.59,252.16 507.34,255.35 509.97,257.27 512.46,257.91"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="14.00" length="27.75" width="3.00" shape="499.10,249.19 501.96,255.80 502.92,262.41 501.96,269.01 499.10,275.62"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.59" length="8.26" width="3.00" shape="499.10,249.19 501.76,255.63 501.61,256.92"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="8.59" length="14.92" width="3.00" shape="501.61,256.92 501.23,260.23 497.51,262.99 490.61,263.91"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="490.61,257.91 493.29,257.55 494.73,256.48 494.94,254.69 493.91,252.19"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="14.00" length="21.86" width="3.00" shape="490.61,257.91 512.46,257.91"/>
        <lane id=":C1_8_1" index="1" speed="14.00" length="21.86" width="3.00" shape="490.61,260.91 512.46,260.91"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="8.59" length="4.60" width="3.00" shape="490.61,260.91 495.17,261.51"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="8.59" length="18.58" width="3.00" shape="495.17,261.51 497.51,261.83 501.23,264.58 501.76,269.18 499.10,275.62"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="5.58" length="9.00" width="3.00" shape="493.91,272.62 494.94,270.12 494.73,268.33 493.29,267.26 490.61,266.91"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="12.42" length="21.45" width="3.00" shape="493.91,272.62 496.12,267.51 496.86,262.41 496.12,257.30 493.91,252.19"/>
        <lane id=":C1_12_1" index="1" speed="13.28" length="24.60" width="3.00" shape="496.50,274.12 499.04,268.26 499.89,262.41 499.04,256.55 496.50,250.69"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="12.47" length="3.32" width="3.00" shape="496.50,274.12 498.35,271.35"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="12.47" length="18.27" width="3.00" shape="498.35,271.35 500.36,268.34 504.31,264.21 508.34,261.73 512.46,260.91"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="403.83,446.06 402.03,444.21 399.06,442.90 394.92,442.11 389.61,441.84"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="14.00" length="21.86" width="3.00" shape="403.83,446.06 392.91,427.13"/>
        <lane id=":C2_1_1" index="1" speed="14.00" length="21.86" width="3.00" shape="406.43,444.56 395.50,425.63"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="12.47" length="3.14" width="3.00" shape="406.43,444.56 405.43,441.58"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="12.47" length="18.46" width="3.00" shape="405.43,441.58 405.09,440.57 405.22,435.84 406.82,430.36 409.90,424.13"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="10.57" length="15.36" width="3.00" shape="415.09,427.13 412.67,431.86 411.28,435.84 410.93,439.07 411.63,441.56"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="14.00" length="27.75" width="3.00" shape="412.50,425.63 408.20,431.41 402.96,435.54 396.76,438.02 389.61,438.84"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.59" length="8.26" width="3.00" shape="412.50,425.63 408.25,431.15 407.06,431.66"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="8.59" length="14.92" width="3.00" shape="407.06,431.66 404.00,432.99 399.75,431.15 395.50,425.63"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="400.70,422.63 402.35,424.77 404.00,425.49 405.65,424.77 407.30,422.63"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="14.00" length="21.86" width="3.00" shape="400.70,422.63 411.63,441.56"/>
        <lane id=":C2_8_1" index="1" speed="14.00" length="21.86" width="3.00" shape="398.10,424.13 409.03,443.06"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="8.59" length="4.60" width="3.00" shape="398.10,424.13 399.86,428.38"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="8.59" length="18.58" width="3.00" shape="399.86,428.38 400.76,430.57 400.23,435.16 396.51,437.92 389.61,438.84"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="5.58" length="9.00" width="3.00" shape="389.61,432.84 392.29,432.49 393.73,431.41 393.94,429.63 392.91,427.13"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="12.42" length="21.45" width="3.00" shape="389.61,432.84 395.14,432.20 399.93,430.29 403.98,427.10 407.30,422.63"/>
        <lane id=":C2_12_1" index="1" speed="13.28" length="24.60" width="3.00" shape="389.61,435.84 395.95,435.11 401.44,432.91 406.09,429.25 409.90,424.13"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="12.47" length="3.32" width="3.00" shape="389.61,435.84 392.92,436.06"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="12.47" length="18.27" width="3.00" shape="392.92,436.06 396.54,436.29 402.09,437.65 406.26,439.90 409.03,443.06"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="216.39,441.84 211.08,442.11 206.94,442.90 203.97,444.21 202.17,446.06"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="14.00" length="27.75" width="3.00" shape="216.39,438.84 209.24,438.02 203.04,435.54 197.80,431.41 193.50,425.63"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="216.39,438.84 209.49,437.92 208.45,437.15"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.59" length="14.92" width="3.00" shape="208.45,437.15 205.77,435.16 205.24,430.57 207.90,424.13"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="213.09,427.13 212.06,429.63 212.27,431.41 213.71,432.49 216.39,432.84"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="14.00" length="21.86" width="3.00" shape="213.09,427.13 202.17,446.06"/>
        <lane id=":C3_4_1" index="1" speed="14.00" length="21.86" width="3.00" shape="210.50,425.63 199.57,444.56"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="8.59" length="4.60" width="3.00" shape="210.50,425.63 207.69,429.28"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="8.59" length="18.58" width="3.00" shape="207.69,429.28 206.25,431.15 202.00,432.99 197.75,431.15 193.50,425.63"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="198.70,422.63 200.35,424.77 202.00,425.49 203.65,424.77 205.30,422.63"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="12.42" length="21.45" width="3.00" shape="198.70,422.63 202.02,427.10 206.07,430.29 210.86,432.20 216.39,432.84"/>
        <lane id=":C3_8_1" index="1" speed="13.28" length="24.60" width="3.00" shape="196.10,424.13 199.91,429.25 204.56,432.91 210.05,435.11 216.39,435.84"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="12.47" length="3.32" width="3.00" shape="196.10,424.13 197.57,427.11"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="12.47" length="18.27" width="3.00" shape="197.57,427.11 199.18,430.36 200.78,435.84 200.91,440.57 199.57,444.56"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="10.57" length="15.36" width="3.00" shape="194.37,441.56 195.07,439.07 194.72,435.84 193.33,431.86 190.91,427.13"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="14.00" length="21.86" width="3.00" shape="194.37,441.56 205.30,422.63"/>
        <lane id=":C3_12_1" index="1" speed="14.00" length="21.86" width="3.00" shape="196.97,443.06 207.90,424.13"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="12.47" length="3.14" width="3.00" shape="196.97,443.06 199.04,440.70"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="12.47" length="18.46" width="3.00" shape="199.04,440.70 199.74,439.90 203.91,437.65 209.46,436.29 216.39,435.84"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="10.57" length="15.36" width="3.00" shape="104.30,277.12 101.41,272.65 98.66,269.46 96.03,267.54 93.54,266.91"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="14.00" length="27.75" width="3.00" shape="106.90,275.62 104.04,269.01 103.08,262.41 104.04,255.80 106.90,249.19"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="106.90,275.62 104.24,269.18 104.39,267.89"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.59" length="14.92" width="3.00" shape="104.39,267.89 104.77,264.58 108.49,261.83 115.39,260.91"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="115.39,266.91 112.71,267.26 111.27,268.33 111.06,270.12 112.09,272.62"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="14.00" length="21.86" width="3.00" shape="115.39,266.91 93.54,266.91"/>
        <lane id=":C4_4_1" index="1" speed="14.00" length="21.86" width="3.00" shape="115.39,263.91 93.54,263.91"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="8.59" length="4.60" width="3.00" shape="115.39,263.91 110.83,263.30"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="8.59" length="18.58" width="3.00" shape="110.83,263.30 108.49,262.99 104.77,260.23 104.24,255.63 106.90,249.19"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="5.58" length="9.00" width="3.00" shape="112.09,252.19 111.06,254.69 111.27,256.48 112.71,257.55 115.39,257.91"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="12.42" length="21.45" width="3.00" shape="112.09,252.19 109.88,257.30 109.14,262.41 109.88,267.51 112.09,272.62"/>
        <lane id=":C4_8_1" index="1" speed="13.28" length="24.60" width="3.00" shape="109.50,250.69 106.96,256.55 106.11,262.41 106.96,268.26 109.50,274.12"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="12.47" length="3.32" width="3.00" shape="109.50,250.69 107.65,253.46"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="12.47" length="18.27" width="3.00" shape="107.65,253.46 105.64,256.47 101.69,260.60 97.66,263.08 93.54,263.91"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="10.57" length="15.36" width="3.00" shape="93.54,257.91 96.03,257.27 98.66,255.35 101.41,252.16 104.30,247.69"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="14.00" length="21.86" width="3.00" shape="93.54,257.91 115.39,257.91"/>
        <lane id=":C4_12_1" index="1" speed="14.00" length="21.86" width="3.00" shape="93.54,260.91 115.39,260.91"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="12.47" length="3.14" width="3.00" shape="93.54,260.91 96.62,261.52"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="12.47" length="18.46" width="3.00" shape="96.62,261.52 97.66,261.73 101.69,264.21 105.64,268.34 109.50,274.12"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="205.30,102.18 203.65,100.04 202.00,99.33 200.35,100.04 198.70,102.18"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="14.00" length="21.86" width="3.00" shape="205.30,102.18 194.37,83.25"/>
        <lane id=":C5_1_1" index="1" speed="14.00" length="21.86" width="3.00" shape="207.90,100.68 196.97,81.75"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="8.59" length="4.60" width="3.00" shape="207.90,100.68 206.14,96.43"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="8.59" length="18.58" width="3.00" shape="206.14,96.43 205.24,94.25 205.77,89.65 209.49,86.89 216.39,85.97"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="5.58" length="9.00" width="3.00" shape="216.39,91.97 213.71,92.33 212.27,93.40 212.06,95.18 213.09,97.68"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="12.42" length="21.45" width="3.00" shape="216.39,91.97 210.86,92.61 206.07,94.52 202.02,97.71 198.70,102.18"/>
        <lane id=":C5_5_1" index="1" speed="13.28" length="24.60" width="3.00" shape="216.39,88.97 210.05,89.70 204.56,91.90 199.91,95.56 196.10,100.68"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="12.47" length="3.32" width="3.00" shape="216.39,88.97 213.08,88.75"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="12.47" length="18.27" width="3.00" shape="213.08,88.75 209.46,88.52 203.91,87.17 199.74,84.91 196.97,81.75"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="10.57" length="15.36" width="3.00" shape="202.17,78.75 203.97,80.60 206.94,81.92 211.08,82.71 216.39,82.97"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="14.00" length="21.86" width="3.00" shape="202.17,78.75 213.09,97.68"/>
        <lane id=":C5_9_1" index="1" speed="14.00" length="21.86" width="3.00" shape="199.57,80.25 210.50,99.18"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="12.47" length="3.14" width="3.00" shape="199.57,80.25 200.57,83.23"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="12.47" length="18.46" width="3.00" shape="200.57,83.23 200.91,84.24 200.78,88.97 199.18,94.45 196.10,100.68"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="10.57" length="15.36" width="3.00" shape="190.91,97.68 193.33,92.95 194.72,88.97 195.07,85.74 194.37,83.25"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="14.00" length="27.75" width="3.00" shape="193.50,99.18 197.80,93.40 203.04,89.27 209.24,86.79 216.39,85.97"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="8.59" length="8.26" width="3.00" shape="193.50,99.18 197.75,93.66 198.94,93.15"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="8.59" length="14.92" width="3.00" shape="198.94,93.15 202.00,91.83 206.25,93.66 210.50,99.18"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="407.30,102.18 405.65,100.04 404.00,99.33 402.35,100.04 400.70,102.18"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="12.42" length="21.45" width="3.00" shape="407.30,102.18 403.98,97.71 399.93,94.52 395.14,92.61 389.61,91.97"/>
        <lane id=":C6_1_1" index="1" speed="13.28" length="24.60" width="3.00" shape="409.90,100.68 406.09,95.56 401.44,91.90 395.95,89.70 389.61,88.97"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="12.47" length="3.32" width="3.00" shape="409.90,100.68 408.43,97.70"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="12.47" length="18.27" width="3.00" shape="408.43,97.70 406.82,94.45 405.22,88.97 405.09,84.24 406.43,80.25"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="10.57" length="15.36" width="3.00" shape="411.63,83.25 410.93,85.74 411.28,88.97 412.67,92.95 415.09,97.68"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="14.00" length="21.86" width="3.00" shape="411.63,83.25 400.70,102.18"/>
        <lane id=":C6_5_1" index="1" speed="14.00" length="21.86" width="3.00" shape="409.03,81.75 398.10,100.68"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="12.47" length="3.14" width="3.00" shape="409.03,81.75 406.96,84.11"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="12.47" length="18.46" width="3.00" shape="406.96,84.11 406.26,84.91 402.09,87.17 396.54,88.52 389.61,88.97"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="10.57" length="15.36" width="3.00" shape="389.61,82.97 394.92,82.71 399.06,81.92 402.03,80.60 403.83,78.75"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="14.00" length="27.75" width="3.00" shape="389.61,85.97 396.76,86.79 402.96,89.27 408.20,93.40 412.50,99.18"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="8.59" length="8.26" width="3.00" shape="389.61,85.97 396.51,86.89 397.55,87.66"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" speed="8.59" length="14.92" width="3.00" shape="397.55,87.66 400.23,89.65 400.76,94.25 398.10,100.68"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="5.58" length="9.00" width="3.00" shape="392.91,97.68 393.94,95.18 393.73,93.40 392.29,92.33 389.61,91.97"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="14.00" length="21.86" width="3.00" shape="392.91,97.68 403.83,78.75"/>
        <lane id=":C6_12_1" index="1" speed="14.00" length="21.86" width="3.00" shape="395.50,99.18 406.43,80.25"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" speed="8.59" length="4.60" width="3.00" shape="395.50,99.18 398.31,95.54"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="8.59" length="18.58" width="3.00" shape="398.31,95.54 399.75,93.66 404.00,91.83 408.25,93.66 412.50,99.18"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="14.00" length="30.90" width="3.00" shape="602.70,247.69 605.89,255.05 606.95,262.41 605.89,269.76 602.70,277.12"/>
        <lane id=":D1_0_1" index="1" speed="14.00" length="27.75" width="3.00" shape="600.10,249.19 602.96,255.80 603.92,262.41 602.96,269.01 600.10,275.62"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="600.10,249.19 602.76,255.63 602.61,256.92"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="8.59" length="14.92" width="3.00" shape="602.61,256.92 602.23,260.23 598.51,262.99 591.61,263.91"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="591.61,257.91 594.29,257.55 595.73,256.48 595.94,254.69 594.91,252.19"/>
        <lane id=":D1_3_1" index="1" speed="7.24" length="16.09" width="3.00" shape="591.61,260.91 596.40,260.27 598.98,258.35 599.35,255.16 597.50,250.69"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.59" length="23.18" width="3.00" shape="591.61,260.91 598.51,261.83 602.23,264.58 602.76,269.18 600.10,275.62"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="5.58" length="9.00" width="3.00" shape="594.91,272.62 595.94,270.12 595.73,268.33 594.29,267.26 591.61,266.91"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="12.42" length="21.45" width="3.00" shape="594.91,272.62 597.12,267.51 597.86,262.41 597.12,257.30 594.91,252.19"/>
        <lane id=":D1_7_1" index="1" speed="13.28" length="24.60" width="3.00" shape="597.50,274.12 600.04,268.26 600.89,262.41 600.04,256.55 597.50,250.69"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="14.00" length="30.90" width="3.00" shape="465.59,514.60 460.81,521.03 454.97,525.63 448.07,528.39 440.11,529.31"/>
        <lane id=":D2_0_1" index="1" speed="14.00" length="27.75" width="3.00" shape="463.00,513.10 458.70,518.88 453.46,523.01 447.26,525.49 440.11,526.31"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="463.00,513.10 458.75,518.62 457.56,519.13"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="8.59" length="14.92" width="3.00" shape="457.56,519.13 454.50,520.45 450.25,518.62 446.00,513.10"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="451.20,510.10 452.85,512.24 454.50,512.95 456.15,512.24 457.80,510.10"/>
        <lane id=":D2_3_1" index="1" speed="7.24" length="16.09" width="3.00" shape="448.60,511.60 451.55,515.43 454.50,516.70 457.45,515.43 460.40,511.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.59" length="23.18" width="3.00" shape="448.60,511.60 451.26,518.03 450.73,522.63 447.01,525.39 440.11,526.31"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="5.58" length="9.00" width="3.00" shape="440.11,520.31 442.79,519.95 444.23,518.88 444.44,517.10 443.41,514.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="12.42" length="21.45" width="3.00" shape="440.11,520.31 445.64,519.67 450.43,517.76 454.48,514.57 457.80,510.10"/>
        <lane id=":D2_7_1" index="1" speed="13.28" length="24.60" width="3.00" shape="440.11,523.31 446.45,522.58 451.94,520.38 456.59,516.72 460.40,511.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="14.00" length="30.90" width="3.00" shape="165.89,529.31 157.93,528.39 151.03,525.63 145.19,521.03 140.41,514.60"/>
        <lane id=":D3_0_1" index="1" speed="14.00" length="27.75" width="3.00" shape="165.89,526.31 158.74,525.49 152.54,523.01 147.30,518.88 143.00,513.10"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="165.89,526.31 158.99,525.39 157.95,524.62"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="8.59" length="14.92" width="3.00" shape="157.95,524.62 155.27,522.63 154.74,518.03 157.40,511.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="162.59,514.60 161.56,517.10 161.77,518.88 163.21,519.95 165.89,520.31"/>
        <lane id=":D3_3_1" index="1" speed="7.24" length="16.09" width="3.00" shape="160.00,513.10 158.15,517.57 158.52,520.76 161.10,522.67 165.89,523.31"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.59" length="23.18" width="3.00" shape="160.00,513.10 155.75,518.62 151.50,520.45 147.25,518.62 143.00,513.10"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="5.58" length="9.00" width="3.00" shape="148.20,510.10 149.85,512.24 151.50,512.95 153.15,512.24 154.80,510.10"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="12.42" length="21.45" width="3.00" shape="148.20,510.10 151.52,514.57 155.57,517.76 160.36,519.67 165.89,520.31"/>
        <lane id=":D3_7_1" index="1" speed="13.28" length="24.60" width="3.00" shape="145.60,511.60 149.41,516.72 154.06,520.38 159.55,522.58 165.89,523.31"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="14.00" length="30.90" width="3.00" shape="3.30,277.12 0.11,269.76 -0.95,262.41 0.11,255.05 3.30,247.69"/>
        <lane id=":D4_0_1" index="1" speed="14.00" length="27.75" width="3.00" shape="5.90,275.62 3.04,269.01 2.08,262.41 3.04,255.80 5.90,249.19"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.59" length="8.26" width="3.00" shape="5.90,275.62 3.24,269.18 3.39,267.89"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="8.59" length="14.92" width="3.00" shape="3.39,267.89 3.77,264.58 7.49,261.83 14.39,260.91"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="14.39,266.91 11.71,267.26 10.27,268.33 10.06,270.12 11.09,272.62"/>
        <lane id=":D4_3_1" index="1" speed="7.24" length="16.09" width="3.00" shape="14.39,263.91 9.60,264.54 7.02,266.46 6.65,269.65 8.50,274.12"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="8.59" length="23.18" width="3.00" shape="14.39,263.91 7.49,262.99 3.77,260.23 3.24,255.63 5.90,249.19"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="5.58" length="9.00" width="3.00" shape="11.09,252.19 10.06,254.69 10.27,256.48 11.71,257.55 14.39,257.91"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="12.42" length="21.45" width="3.00" shape="11.09,252.19 8.88,257.30 8.14,262.41 8.88,267.51 11.09,272.62"/>
        <lane id=":D4_7_1" index="1" speed="13.28" length="24.60" width="3.00" shape="8.50,250.69 5.96,256.55 5.11,262.41 5.96,268.26 8.50,274.12"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="154.80,14.71 153.15,12.57 151.50,11.86 149.85,12.57 148.20,14.71"/>
        <lane id=":D5_0_1" index="1" speed="7.24" length="16.09" width="3.00" shape="157.40,13.21 154.45,9.38 151.50,8.11 148.55,9.38 145.60,13.21"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="8.59" length="23.18" width="3.00" shape="157.40,13.21 154.74,6.78 155.27,2.18 158.99,-0.58 165.89,-1.50"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="5.58" length="9.00" width="3.00" shape="165.89,4.50 163.21,4.86 161.77,5.93 161.56,7.71 162.59,10.21"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="12.42" length="21.45" width="3.00" shape="165.89,4.50 160.36,5.14 155.57,7.05 151.52,10.25 148.20,14.71"/>
        <lane id=":D5_4_1" index="1" speed="13.28" length="24.60" width="3.00" shape="165.89,1.50 159.55,2.23 154.06,4.43 149.41,8.09 145.60,13.21"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="14.00" length="30.90" width="3.00" shape="140.41,10.21 145.19,3.78 151.03,-0.82 157.93,-3.58 165.89,-4.50"/>
        <lane id=":D5_6_1" index="1" speed="14.00" length="27.75" width="3.00" shape="143.00,11.71 147.30,5.93 152.54,1.80 158.74,-0.67 165.89,-1.50"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="8.59" length="8.26" width="3.00" shape="143.00,11.71 147.25,6.20 148.44,5.68"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="8.59" length="14.92" width="3.00" shape="148.44,5.68 151.50,4.36 155.75,6.20 160.00,11.71"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="5.58" length="9.00" width="3.00" shape="457.80,14.71 456.15,12.57 454.50,11.86 452.85,12.57 451.20,14.71"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="12.42" length="21.45" width="3.00" shape="457.80,14.71 454.48,10.25 450.43,7.05 445.64,5.14 440.11,4.50"/>
        <lane id=":D6_1_1" index="1" speed="13.28" length="24.60" width="3.00" shape="460.40,13.21 456.59,8.09 451.94,4.43 446.45,2.23 440.11,1.50"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="14.00" length="30.90" width="3.00" shape="440.11,-4.50 448.07,-3.58 454.97,-0.82 460.81,3.78 465.59,10.21"/>
        <lane id=":D6_3_1" index="1" speed="14.00" length="27.75" width="3.00" shape="440.11,-1.50 447.26,-0.67 453.46,1.80 458.70,5.93 463.00,11.71"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="8.59" length="8.26" width="3.00" shape="440.11,-1.50 447.01,-0.58 448.05,0.19"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="8.59" length="14.92" width="3.00" shape="448.05,0.19 450.73,2.18 451.26,6.78 448.60,13.21"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="5.58" length="9.00" width="3.00" shape="443.41,10.21 444.44,7.71 444.23,5.93 442.79,4.86 440.11,4.50"/>
        <lane id=":D6_6_1" index="1" speed="7.24" length="16.09" width="3.00" shape="446.00,11.71 447.85,7.25 447.48,4.05 444.90,2.14 440.11,1.50"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="8.59" length="23.18" width="3.00" shape="446.00,11.71 450.25,6.20 454.50,4.36 458.75,6.20 463.00,11.71"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="317.39,257.91 389.61,257.91"/>
        <lane id="A1B1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="317.39,260.91 389.61,260.91"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="14.00" length="72.22" width="3.00" shape="314.09,272.62 350.20,335.16"/>
        <lane id="A1B2_1" index="1" speed="14.00" length="72.22" width="3.00" shape="311.50,274.12 347.60,336.66"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="14.00" length="72.22" width="3.00" shape="299.70,277.12 263.59,339.66"/>
        <lane id="A1B3_1" index="1" speed="14.00" length="72.22" width="3.00" shape="297.10,275.62 261.00,338.16"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="14.00" length="72.22" width="3.00" shape="288.61,266.91 216.39,266.91"/>
        <lane id="A1B4_1" index="1" speed="14.00" length="72.22" width="3.00" shape="288.61,263.91 216.39,263.91"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="14.00" length="72.22" width="3.00" shape="291.91,252.19 255.80,189.65"/>
        <lane id="A1B5_1" index="1" speed="14.00" length="72.22" width="3.00" shape="294.50,250.69 258.40,188.15"/>
    </edge>
    <edge id="A1B6" from="A1" to="B6" priority="-1">
        <lane id="A1B6_0" index="0" speed="14.00" length="72.22" width="3.00" shape="306.30,247.69 342.41,185.15"/>
        <lane id="A1B6_1" index="1" speed="14.00" length="72.22" width="3.00" shape="308.90,249.19 345.00,186.65"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="389.61,266.91 317.39,266.91"/>
        <lane id="B1A1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="389.61,263.91 317.39,263.91"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="14.00" length="72.22" width="3.00" shape="400.70,277.12 364.59,339.66"/>
        <lane id="B1B2_1" index="1" speed="14.00" length="72.22" width="3.00" shape="398.10,275.62 362.00,338.16"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" speed="14.00" length="72.22" width="3.00" shape="392.91,252.19 356.80,189.65"/>
        <lane id="B1B6_1" index="1" speed="14.00" length="72.22" width="3.00" shape="395.50,250.69 359.40,188.15"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="14.00" length="79.14" width="3.00" shape="411.46,257.91 490.61,257.91"/>
        <lane id="B1C1_1" index="1" speed="14.00" length="79.14" width="3.00" shape="411.46,260.91 490.61,260.91"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="342.41,339.66 306.30,277.12"/>
        <lane id="B2A1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="345.00,338.16 308.90,275.62"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="356.80,335.16 392.91,272.62"/>
        <lane id="B2B1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="359.40,336.66 395.50,274.12"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="14.00" length="72.22" width="3.00" shape="339.11,354.37 266.89,354.37"/>
        <lane id="B2B3_1" index="1" speed="14.00" length="72.22" width="3.00" shape="339.11,351.37 266.89,351.37"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="14.00" length="79.14" width="3.00" shape="361.13,354.09 400.70,422.63"/>
        <lane id="B2C2_1" index="1" speed="14.00" length="79.14" width="3.00" shape="358.53,355.59 398.10,424.13"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="255.80,335.16 291.91,272.62"/>
        <lane id="B3A1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="258.40,336.66 294.50,274.12"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="14.00" length="72.22" width="3.00" shape="266.89,345.37 339.11,345.37"/>
        <lane id="B3B2_1" index="1" speed="14.00" length="72.22" width="3.00" shape="266.89,348.37 339.11,348.37"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="14.00" length="72.22" width="3.00" shape="241.41,339.66 205.30,277.12"/>
        <lane id="B3B4_1" index="1" speed="14.00" length="72.22" width="3.00" shape="244.00,338.16 207.90,275.62"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="14.00" length="79.14" width="3.00" shape="252.67,358.59 213.09,427.13"/>
        <lane id="B3C3_1" index="1" speed="14.00" length="79.14" width="3.00" shape="250.07,357.09 210.50,425.63"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="216.39,257.91 288.61,257.91"/>
        <lane id="B4A1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="216.39,260.91 288.61,260.91"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="14.00" length="72.22" width="3.00" shape="213.09,272.62 249.20,335.16"/>
        <lane id="B4B3_1" index="1" speed="14.00" length="72.22" width="3.00" shape="210.50,274.12 246.60,336.66"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="14.00" length="72.22" width="3.00" shape="205.30,247.69 241.41,185.15"/>
        <lane id="B4B5_1" index="1" speed="14.00" length="72.22" width="3.00" shape="207.90,249.19 244.00,186.65"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="14.00" length="79.14" width="3.00" shape="194.54,266.91 115.39,266.91"/>
        <lane id="B4C4_1" index="1" speed="14.00" length="79.14" width="3.00" shape="194.54,263.91 115.39,263.91"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="263.59,185.15 299.70,247.69"/>
        <lane id="B5A1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="261.00,186.65 297.10,249.19"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="14.00" length="72.22" width="3.00" shape="249.20,189.65 213.09,252.19"/>
        <lane id="B5B4_1" index="1" speed="14.00" length="72.22" width="3.00" shape="246.60,188.15 210.50,250.69"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="14.00" length="72.22" width="3.00" shape="266.89,170.44 339.11,170.44"/>
        <lane id="B5B6_1" index="1" speed="14.00" length="72.22" width="3.00" shape="266.89,173.44 339.11,173.44"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="14.00" length="79.14" width="3.00" shape="244.87,170.72 205.30,102.18"/>
        <lane id="B5C5_1" index="1" speed="14.00" length="79.14" width="3.00" shape="247.47,169.22 207.90,100.68"/>
    </edge>
    <edge id="B6A1" from="B6" to="A1" priority="-1">
        <lane id="B6A1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="350.20,189.65 314.09,252.19"/>
        <lane id="B6A1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="347.60,188.15 311.50,250.69"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" speed="14.00" length="72.22" width="3.00" shape="364.59,185.15 400.70,247.69"/>
        <lane id="B6B1_1" index="1" speed="14.00" length="72.22" width="3.00" shape="362.00,186.65 398.10,249.19"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="14.00" length="72.22" width="3.00" shape="339.11,179.44 266.89,179.44"/>
        <lane id="B6B5_1" index="1" speed="14.00" length="72.22" width="3.00" shape="339.11,176.44 266.89,176.44"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="14.00" length="79.14" width="3.00" shape="353.33,166.22 392.91,97.68"/>
        <lane id="B6C6_1" index="1" speed="14.00" length="79.14" width="3.00" shape="355.93,167.72 395.50,99.18"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="14.00" length="79.14" width="3.00" shape="490.61,266.91 411.46,266.91"/>
        <lane id="C1B1_1" index="1" speed="14.00" length="79.14" width="3.00" shape="490.61,263.91 411.46,263.91"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="14.00" length="173.22" width="3.00" shape="501.70,277.12 415.09,427.13"/>
        <lane id="C1C2_1" index="1" speed="14.00" length="173.22" width="3.00" shape="499.10,275.62 412.50,425.63"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" speed="14.00" length="173.22" width="3.00" shape="493.91,252.19 407.30,102.18"/>
        <lane id="C1C6_1" index="1" speed="14.00" length="173.22" width="3.00" shape="496.50,250.69 409.90,100.68"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="14.00" length="79.14" width="3.00" shape="512.46,257.91 591.61,257.91"/>
        <lane id="C1D1_1" index="1" speed="14.00" length="79.14" width="3.00" shape="512.46,260.91 591.61,260.91"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="14.00" length="79.14" width="3.00" shape="392.91,427.13 353.33,358.59"/>
        <lane id="C2B2_1" index="1" speed="14.00" length="79.14" width="3.00" shape="395.50,425.63 355.93,357.09"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="14.00" length="173.22" width="3.00" shape="407.30,422.63 493.91,272.62"/>
        <lane id="C2C1_1" index="1" speed="14.00" length="173.22" width="3.00" shape="409.90,424.13 496.50,274.12"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="14.00" length="173.22" width="3.00" shape="389.61,441.84 216.39,441.84"/>
        <lane id="C2C3_1" index="1" speed="14.00" length="173.22" width="3.00" shape="389.61,438.84 216.39,438.84"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="14.00" length="79.14" width="3.00" shape="411.63,441.56 451.20,510.10"/>
        <lane id="C2D2_1" index="1" speed="14.00" length="79.14" width="3.00" shape="409.03,443.06 448.60,511.60"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="14.00" length="79.14" width="3.00" shape="205.30,422.63 244.87,354.09"/>
        <lane id="C3B3_1" index="1" speed="14.00" length="79.14" width="3.00" shape="207.90,424.13 247.47,355.59"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="14.00" length="173.22" width="3.00" shape="216.39,432.84 389.61,432.84"/>
        <lane id="C3C2_1" index="1" speed="14.00" length="173.22" width="3.00" shape="216.39,435.84 389.61,435.84"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="14.00" length="173.22" width="3.00" shape="190.91,427.13 104.30,277.12"/>
        <lane id="C3C4_1" index="1" speed="14.00" length="173.22" width="3.00" shape="193.50,425.63 106.90,275.62"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="14.00" length="79.14" width="3.00" shape="202.17,446.06 162.59,514.60"/>
        <lane id="C3D3_1" index="1" speed="14.00" length="79.14" width="3.00" shape="199.57,444.56 160.00,513.10"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="14.00" length="79.14" width="3.00" shape="115.39,257.91 194.54,257.91"/>
        <lane id="C4B4_1" index="1" speed="14.00" length="79.14" width="3.00" shape="115.39,260.91 194.54,260.91"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="14.00" length="173.22" width="3.00" shape="112.09,272.62 198.70,422.63"/>
        <lane id="C4C3_1" index="1" speed="14.00" length="173.22" width="3.00" shape="109.50,274.12 196.10,424.13"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="14.00" length="173.22" width="3.00" shape="104.30,247.69 190.91,97.68"/>
        <lane id="C4C5_1" index="1" speed="14.00" length="173.22" width="3.00" shape="106.90,249.19 193.50,99.18"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="14.00" length="79.14" width="3.00" shape="93.54,266.91 14.39,266.91"/>
        <lane id="C4D4_1" index="1" speed="14.00" length="79.14" width="3.00" shape="93.54,263.91 14.39,263.91"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="14.00" length="79.14" width="3.00" shape="213.09,97.68 252.67,166.22"/>
        <lane id="C5B5_1" index="1" speed="14.00" length="79.14" width="3.00" shape="210.50,99.18 250.07,167.72"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="14.00" length="173.22" width="3.00" shape="198.70,102.18 112.09,252.19"/>
        <lane id="C5C4_1" index="1" speed="14.00" length="173.22" width="3.00" shape="196.10,100.68 109.50,250.69"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="14.00" length="173.22" width="3.00" shape="216.39,82.97 389.61,82.97"/>
        <lane id="C5C6_1" index="1" speed="14.00" length="173.22" width="3.00" shape="216.39,85.97 389.61,85.97"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="14.00" length="79.14" width="3.00" shape="194.37,83.25 154.80,14.71"/>
        <lane id="C5D5_1" index="1" speed="14.00" length="79.14" width="3.00" shape="196.97,81.75 157.40,13.21"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="14.00" length="79.14" width="3.00" shape="400.70,102.18 361.13,170.72"/>
        <lane id="C6B6_1" index="1" speed="14.00" length="79.14" width="3.00" shape="398.10,100.68 358.53,169.22"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" speed="14.00" length="173.22" width="3.00" shape="415.09,97.68 501.70,247.69"/>
        <lane id="C6C1_1" index="1" speed="14.00" length="173.22" width="3.00" shape="412.50,99.18 499.10,249.19"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="14.00" length="173.22" width="3.00" shape="389.61,91.97 216.39,91.97"/>
        <lane id="C6C5_1" index="1" speed="14.00" length="173.22" width="3.00" shape="389.61,88.97 216.39,88.97"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="14.00" length="79.14" width="3.00" shape="403.83,78.75 443.41,10.21"/>
        <lane id="C6D6_1" index="1" speed="14.00" length="79.14" width="3.00" shape="406.43,80.25 446.00,11.71"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="14.00" length="79.14" width="3.00" shape="591.61,266.91 512.46,266.91"/>
        <lane id="D1C1_1" index="1" speed="14.00" length="79.14" width="3.00" shape="591.61,263.91 512.46,263.91"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="14.00" length="274.22" width="3.00" shape="602.70,277.12 465.59,514.60"/>
        <lane id="D1D2_1" index="1" speed="14.00" length="274.22" width="3.00" shape="600.10,275.62 463.00,513.10"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" speed="14.00" length="274.22" width="3.00" shape="594.91,252.19 457.80,14.71"/>
        <lane id="D1D6_1" index="1" speed="14.00" length="274.22" width="3.00" shape="597.50,250.69 460.40,13.21"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="14.00" length="79.14" width="3.00" shape="443.41,514.60 403.83,446.06"/>
        <lane id="D2C2_1" index="1" speed="14.00" length="79.14" width="3.00" shape="446.00,513.10 406.43,444.56"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="14.00" length="274.22" width="3.00" shape="457.80,510.10 594.91,272.62"/>
        <lane id="D2D1_1" index="1" speed="14.00" length="274.22" width="3.00" shape="460.40,511.60 597.50,274.12"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="14.00" length="274.22" width="3.00" shape="440.11,529.31 165.89,529.31"/>
        <lane id="D2D3_1" index="1" speed="14.00" length="274.22" width="3.00" shape="440.11,526.31 165.89,526.31"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="14.00" length="79.14" width="3.00" shape="154.80,510.10 194.37,441.56"/>
        <lane id="D3C3_1" index="1" speed="14.00" length="79.14" width="3.00" shape="157.40,511.60 196.97,443.06"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="14.00" length="274.22" width="3.00" shape="165.89,520.31 440.11,520.31"/>
        <lane id="D3D2_1" index="1" speed="14.00" length="274.22" width="3.00" shape="165.89,523.31 440.11,523.31"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="14.00" length="274.22" width="3.00" shape="140.41,514.60 3.30,277.12"/>
        <lane id="D3D4_1" index="1" speed="14.00" length="274.22" width="3.00" shape="143.00,513.10 5.90,275.62"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="14.00" length="79.14" width="3.00" shape="14.39,257.91 93.54,257.91"/>
        <lane id="D4C4_1" index="1" speed="14.00" length="79.14" width="3.00" shape="14.39,260.91 93.54,260.91"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="14.00" length="274.22" width="3.00" shape="11.09,272.62 148.20,510.10"/>
        <lane id="D4D3_1" index="1" speed="14.00" length="274.22" width="3.00" shape="8.50,274.12 145.60,511.60"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="14.00" length="274.22" width="3.00" shape="3.30,247.69 140.41,10.21"/>
        <lane id="D4D5_1" index="1" speed="14.00" length="274.22" width="3.00" shape="5.90,249.19 143.00,11.71"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="14.00" length="79.14" width="3.00" shape="162.59,10.21 202.17,78.75"/>
        <lane id="D5C5_1" index="1" speed="14.00" length="79.14" width="3.00" shape="160.00,11.71 199.57,80.25"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="14.00" length="274.22" width="3.00" shape="148.20,14.71 11.09,252.19"/>
        <lane id="D5D4_1" index="1" speed="14.00" length="274.22" width="3.00" shape="145.60,13.21 8.50,250.69"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="14.00" length="274.22" width="3.00" shape="165.89,-4.50 440.11,-4.50"/>
        <lane id="D5D6_1" index="1" speed="14.00" length="274.22" width="3.00" shape="165.89,-1.50 440.11,-1.50"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="14.00" length="79.14" width="3.00" shape="451.20,14.71 411.63,83.25"/>
        <lane id="D6C6_1" index="1" speed="14.00" length="79.14" width="3.00" shape="448.60,13.21 409.03,81.75"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" speed="14.00" length="274.22" width="3.00" shape="465.59,10.21 602.70,247.69"/>
        <lane id="D6D1_1" index="1" speed="14.00" length="274.22" width="3.00" shape="463.00,11.71 600.10,249.19"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="14.00" length="274.22" width="3.00" shape="440.11,4.50 165.89,4.50"/>
        <lane id="D6D5_1" index="1" speed="14.00" length="274.22" width="3.00" shape="440.11,1.50 165.89,1.50"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>

    <junction id="A1" type="unregulated" x="303.00" y="262.41" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B6A1_0 B6A1_1 B5A1_0 B5A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_8_1 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_14_1 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_20_1 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_26_1 :A1_28_0 :A1_29_0 :A1_30_0 :A1_31_0 :A1_32_0 :A1_32_1 :A1_34_0 :A1_35_0" shape="305.00,277.87 315.39,271.87 314.73,269.95 314.89,269.27 315.39,268.79 316.23,268.50 317.39,268.41 317.39,256.41 315.39,256.02 314.89,255.54 314.73,254.87 314.89,254.00 315.39,252.94 305.00,246.94 303.67,248.48 303.00,248.67 302.33,248.48 301.67,247.90 301.00,246.94 290.61,252.94 291.27,254.87 291.11,255.54 290.61,256.02 289.77,256.31 288.61,256.41 288.61,268.41 290.61,268.79 291.11,269.27 291.27,269.95 291.11,270.81 290.61,271.87 301.00,277.87 302.33,276.33 303.00,276.14 303.67,276.33 304.33,276.91"/>
    <junction id="B1" type="traffic_light" x="404.00" y="262.41" incLanes="C1B1_0 C1B1_1 B6B1_0 B6B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_15_0 :B1_4_0 :B1_5_0 :B1_16_0 :B1_7_0 :B1_8_0 :B1_8_1 :B1_17_0 :B1_11_0 :B1_12_0 :B1_12_1 :B1_18_0" shape="411.46,268.41 411.46,256.41 408.63,255.35 407.10,254.04 405.48,252.20 403.78,249.83 402.00,246.94 391.61,252.94 392.27,254.87 392.11,255.54 391.61,256.02 390.77,256.31 389.61,256.41 389.61,268.41 391.61,268.79 392.11,269.27 392.27,269.95 392.11,270.81 391.61,271.87 402.00,277.87 403.78,274.98 405.48,272.61 407.10,270.77 408.63,269.46 410.09,268.67">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="353.50" y="349.87" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_15_0 :B2_4_0 :B2_5_0 :B2_16_0 :B2_7_0 :B2_8_0 :B2_8_1 :B2_17_0 :B2_11_0 :B2_12_0 :B2_12_1 :B2_18_0" shape="352.04,359.34 362.43,353.34 361.92,350.36 362.29,348.37 363.08,346.05 364.28,343.40 365.89,340.41 355.50,334.41 354.17,335.95 353.50,336.14 352.83,335.95 352.17,335.37 351.50,334.41 341.11,340.41 341.77,342.33 341.61,343.01 341.11,343.49 340.27,343.78 339.11,343.87 339.11,355.87 342.50,355.97 345.40,356.26 347.80,356.74 349.71,357.41 351.12,358.28">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="252.50" y="349.87" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_15_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_16_0 :B3_7_0 :B3_8_0 :B3_8_1 :B3_17_0 :B3_11_0 :B3_12_0 :B3_12_1 :B3_18_0" shape="266.89,355.87 266.89,343.87 264.89,343.49 264.39,343.01 264.23,342.33 264.39,341.47 264.89,340.41 254.50,334.41 253.17,335.95 252.50,336.14 251.83,335.95 251.17,335.37 250.50,334.41 240.11,340.41 241.72,343.40 242.92,346.05 243.71,348.37 244.08,350.36 244.03,352.02 243.57,353.34 253.96,359.34 256.29,357.41 258.20,356.74 260.60,356.26 263.50,355.97">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="202.00" y="262.41" incLanes="B3B4_0 B3B4_1 A1B4_0 A1B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_15_0 :B4_3_0 :B4_4_0 :B4_4_1 :B4_16_0 :B4_7_0 :B4_8_0 :B4_8_1 :B4_17_0 :B4_11_0 :B4_12_0 :B4_12_1 :B4_18_0" shape="204.00,277.87 214.39,271.87 213.73,269.95 213.89,269.27 214.39,268.79 215.23,268.50 216.39,268.41 216.39,256.41 214.39,256.02 213.89,255.54 213.73,254.87 213.89,254.00 214.39,252.94 204.00,246.94 202.22,249.83 200.52,252.20 198.90,254.04 197.37,255.35 195.91,256.14 194.54,256.41 194.54,268.41 197.37,269.46 198.90,270.77 200.52,272.61 202.22,274.98">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="252.50" y="174.94" incLanes="A1B5_0 A1B5_1 B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_15_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_16_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_17_0 :B5_12_0 :B5_13_0 :B5_18_0" shape="254.50,190.40 264.89,184.40 264.23,182.48 264.39,181.80 264.89,181.32 265.73,181.03 266.89,180.94 266.89,168.94 263.50,168.84 260.60,168.55 258.20,168.07 256.29,167.40 254.88,166.53 253.96,165.47 243.57,171.47 244.08,174.45 243.71,176.44 242.92,178.76 241.72,181.41 240.11,184.40 250.50,190.40 251.83,188.86 252.50,188.67 253.17,188.86 253.83,189.44">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="2"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="3"  response="100011010000000" foes="110011011100000" cont="1"/>
        <request index="4"  response="000011000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010111000001110" foes="010111000001110" cont="1"/>
        <request index="8"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="9"  response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="10" response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="11" response="100000010000110" foes="110000011100110" cont="1"/>
        <request index="12" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="13" response="000111000001110" foes="000111010001110" cont="0"/>
        <request index="14" response="000111001101110" foes="000111001101110" cont="1"/>
    </junction>
    <junction id="B6" type="traffic_light" x="353.50" y="174.94" incLanes="B1B6_0 B1B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 A1B6_0 A1B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_15_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_16_0 :B6_8_0 :B6_9_0 :B6_17_0 :B6_11_0 :B6_12_0 :B6_12_1 :B6_18_0" shape="355.50,190.40 365.89,184.40 364.28,181.41 363.08,178.76 362.29,176.44 361.92,174.45 361.97,172.79 362.43,171.47 352.04,165.47 349.71,167.40 347.80,168.07 345.40,168.55 342.50,168.84 339.11,168.94 339.11,180.94 341.11,181.32 341.61,181.80 341.77,182.48 341.61,183.34 341.11,184.40 351.50,190.40 352.83,188.86 353.50,188.67 354.17,188.86 354.83,189.44">
        <request index="0"  response="000000001100000" foes="000000001100000" cont="0"/>
        <request index="1"  response="111100011100000" foes="111110011100000" cont="0"/>
        <request index="2"  response="111100011100000" foes="111110011100000" cont="0"/>
        <request index="3"  response="111001011100000" foes="111001011100000" cont="1"/>
        <request index="4"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="5"  response="000010000001000" foes="100011000001111" cont="0"/>
        <request index="6"  response="000010000001000" foes="100011000001111" cont="0"/>
        <request index="7"  response="011010000001000" foes="011011000001110" cont="1"/>
        <request index="8"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="9"  response="111000011100000" foes="111000011101000" cont="0"/>
        <request index="10" response="111000011100110" foes="111000011100110" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000110" cont="0"/>
        <request index="12" response="000010000001000" foes="000011110001110" cont="0"/>
        <request index="13" response="000010000001000" foes="000011110001110" cont="0"/>
        <request index="14" response="000010001101000" foes="000011001101110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="505.00" y="262.41" incLanes="D1C1_0 D1C1_1 C6C1_0 C6C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_15_0 :C1_4_0 :C1_5_0 :C1_16_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_17_0 :C1_11_0 :C1_12_0 :C1_12_1 :C1_18_0" shape="512.46,268.41 512.46,256.41 509.63,255.35 508.10,254.04 506.48,252.20 504.78,249.83 503.00,246.94 492.61,252.94 493.27,254.87 493.11,255.54 492.61,256.02 491.77,256.31 490.61,256.41 490.61,268.41 492.61,268.79 493.11,269.27 493.27,269.95 493.11,270.81 492.61,271.87 503.00,277.87 504.78,274.98 506.48,272.61 508.10,270.77 509.63,269.46 511.09,268.67">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="404.00" y="437.34" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_15_0 :C2_4_0 :C2_5_0 :C2_16_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_17_0 :C2_11_0 :C2_12_0 :C2_12_1 :C2_18_0" shape="402.54,446.81 412.93,440.81 412.42,437.83 412.79,435.84 413.58,433.52 414.78,430.87 416.39,427.88 406.00,421.88 404.67,423.42 404.00,423.61 403.33,423.42 402.67,422.84 402.00,421.88 391.61,427.88 392.27,429.80 392.11,430.48 391.61,430.96 390.77,431.25 389.61,431.34 389.61,443.34 393.00,443.44 395.90,443.73 398.30,444.21 400.21,444.88 401.62,445.75">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="202.00" y="437.34" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_15_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_16_0 :C3_7_0 :C3_8_0 :C3_8_1 :C3_17_0 :C3_11_0 :C3_12_0 :C3_12_1 :C3_18_0" shape="216.39,443.34 216.39,431.34 214.39,430.96 213.89,430.48 213.73,429.80 213.89,428.94 214.39,427.88 204.00,421.88 202.67,423.42 202.00,423.61 201.33,423.42 200.67,422.84 200.00,421.88 189.61,427.88 191.22,430.87 192.42,433.52 193.21,435.84 193.58,437.83 193.53,439.49 193.07,440.81 203.46,446.81 205.79,444.88 207.70,444.21 210.10,443.73 213.00,443.44">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="101.00" y="262.41" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_15_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_16_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_17_0 :C4_11_0 :C4_12_0 :C4_12_1 :C4_18_0" shape="103.00,277.87 113.39,271.87 112.73,269.95 112.89,269.27 113.39,268.79 114.23,268.50 115.39,268.41 115.39,256.41 113.39,256.02 112.89,255.54 112.73,254.87 112.89,254.00 113.39,252.94 103.00,246.94 101.22,249.83 99.52,252.20 97.90,254.04 96.37,255.35 94.91,256.14 93.54,256.41 93.54,268.41 96.37,269.46 97.90,270.77 99.52,272.61 101.22,274.98">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="202.00" y="87.47" incLanes="B5C5_0 B5C5_1 C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_15_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_16_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_17_0 :C5_12_0 :C5_13_0 :C5_18_0" shape="204.00,102.93 214.39,96.93 213.73,95.01 213.89,94.33 214.39,93.85 215.23,93.56 216.39,93.47 216.39,81.47 213.00,81.37 210.10,81.08 207.70,80.60 205.79,79.93 204.38,79.06 203.46,78.00 193.07,84.00 193.58,86.98 193.21,88.97 192.42,91.29 191.22,93.94 189.61,96.93 200.00,102.93 201.33,101.39 202.00,101.20 202.67,101.39 203.33,101.97">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="2"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="3"  response="100011010000000" foes="110011011100000" cont="1"/>
        <request index="4"  response="000011000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010111000001110" foes="010111000001110" cont="1"/>
        <request index="8"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="9"  response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="10" response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="11" response="100000010000110" foes="110000011100110" cont="1"/>
        <request index="12" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="13" response="000111000001110" foes="000111010001110" cont="0"/>
        <request index="14" response="000111001101110" foes="000111001101110" cont="1"/>
    </junction>
    <junction id="C6" type="traffic_light" x="404.00" y="87.47" incLanes="C1C6_0 C1C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_15_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_16_0 :C6_8_0 :C6_9_0 :C6_17_0 :C6_11_0 :C6_12_0 :C6_12_1 :C6_18_0" shape="406.00,102.93 416.39,96.93 414.78,93.94 413.58,91.29 412.79,88.97 412.42,86.98 412.47,85.33 412.93,84.00 402.54,78.00 400.21,79.93 398.30,80.60 395.90,81.08 393.00,81.37 389.61,81.47 389.61,93.47 391.61,93.85 392.11,94.33 392.27,95.01 392.11,95.87 391.61,96.93 402.00,102.93 403.33,101.39 404.00,101.20 404.67,101.39 405.33,101.97">
        <request index="0"  response="000000001100000" foes="000000001100000" cont="0"/>
        <request index="1"  response="111100011100000" foes="111110011100000" cont="0"/>
        <request index="2"  response="111100011100000" foes="111110011100000" cont="0"/>
        <request index="3"  response="111001011100000" foes="111001011100000" cont="1"/>
        <request index="4"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="5"  response="000010000001000" foes="100011000001111" cont="0"/>
        <request index="6"  response="000010000001000" foes="100011000001111" cont="0"/>
        <request index="7"  response="011010000001000" foes="011011000001110" cont="1"/>
        <request index="8"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="9"  response="111000011100000" foes="111000011101000" cont="0"/>
        <request index="10" response="111000011100110" foes="111000011100110" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000110" cont="0"/>
        <request index="12" response="000010000001000" foes="000011110001110" cont="0"/>
        <request index="13" response="000010000001000" foes="000011110001110" cont="0"/>
        <request index="14" response="000010001101000" foes="000011001101110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="606.00" y="262.41" incLanes="D6D1_0 D6D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_0_1 :D1_9_0 :D1_3_0 :D1_3_1 :D1_5_0 :D1_6_0 :D1_7_0 :D1_7_1" shape="604.00,246.94 593.61,252.94 594.27,254.87 594.11,255.54 593.61,256.02 592.77,256.31 591.61,256.41 591.61,268.41 593.61,268.79 594.11,269.27 594.27,269.95 594.11,270.81 593.61,271.87 604.00,277.87 606.48,272.72 607.97,267.56 608.46,262.41 607.97,257.25 606.48,252.10">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="454.50" y="524.81" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_0_1 :D2_9_0 :D2_3_0 :D2_3_1 :D2_5_0 :D2_6_0 :D2_7_0 :D2_7_1" shape="466.89,515.35 456.50,509.35 455.17,510.89 454.50,511.08 453.83,510.89 453.17,510.31 452.50,509.35 442.11,515.35 442.77,517.27 442.61,517.95 442.11,518.43 441.27,518.72 440.11,518.81 440.11,530.81 445.81,530.38 451.02,529.09 455.73,526.95 459.95,523.94 463.67,520.07">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="151.50" y="524.81" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_9_0 :D3_3_0 :D3_3_1 :D3_5_0 :D3_6_0 :D3_7_0 :D3_7_1" shape="165.89,530.81 165.89,518.81 163.89,518.43 163.39,517.95 163.23,517.27 163.39,516.41 163.89,515.35 153.50,509.35 152.17,510.89 151.50,511.08 150.83,510.89 150.17,510.31 149.50,509.35 139.11,515.35 142.33,520.07 146.05,523.94 150.27,526.95 154.98,529.09 160.19,530.38">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="0.00" y="262.41" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_0_1 :D4_9_0 :D4_3_0 :D4_3_1 :D4_5_0 :D4_6_0 :D4_7_0 :D4_7_1" shape="2.00,277.87 12.39,271.87 11.73,269.95 11.89,269.27 12.39,268.79 13.23,268.50 14.39,268.41 14.39,256.41 12.39,256.02 11.89,255.54 11.73,254.87 11.89,254.00 12.39,252.94 2.00,246.94 -0.48,252.10 -1.97,257.25 -2.46,262.41 -1.97,267.56 -0.48,272.72">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D5" type="traffic_light" x="151.50" y="0.00" incLanes="C5D5_0 C5D5_1 D6D5_0 D6D5_1 D4D5_0 D4D5_1" intLanes=":D5_0_0 :D5_0_1 :D5_2_0 :D5_3_0 :D5_4_0 :D5_4_1 :D5_6_0 :D5_6_1 :D5_9_0" shape="153.50,15.46 163.89,9.46 163.23,7.54 163.39,6.87 163.89,6.38 164.73,6.10 165.89,6.00 165.89,-6.00 160.19,-5.57 154.98,-4.28 150.27,-2.13 146.05,0.87 142.33,4.74 139.11,9.46 149.50,15.46 150.83,13.92 151.50,13.73 152.17,13.92 152.83,14.50">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="D6" type="traffic_light" x="454.50" y="0.00" incLanes="D1D6_0 D1D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_3_0 :D6_3_1 :D6_9_0 :D6_6_0 :D6_6_1 :D6_8_0" shape="456.50,15.46 466.89,9.46 463.67,4.74 459.95,0.87 455.73,-2.13 451.02,-4.28 445.81,-5.57 440.11,-6.00 440.11,6.00 442.11,6.38 442.61,6.87 442.77,7.54 442.61,8.41 442.11,9.46 452.50,15.46 453.83,13.92 454.50,13.73 455.17,13.92 455.83,14.50">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>

    <junction id=":B1_15_0" type="internal" x="408.38" y="263.29" incLanes=":B1_3_0 A1B1_0 A1B1_1" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_8_1 :B1_12_0 :B1_12_1 :B1_14_0"/>
    <junction id=":B1_16_0" type="internal" x="400.61" y="256.92" incLanes=":B1_6_0 B2B1_0 B2B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_8_0 :B1_8_1 :B1_10_0 :B1_11_0 :B1_12_0 :B1_12_1"/>
    <junction id=":B1_17_0" type="internal" x="394.17" y="261.51" incLanes=":B1_10_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_6_0 :B1_12_0 :B1_12_1 :B1_14_0"/>
    <junction id=":B1_18_0" type="internal" x="397.35" y="271.35" incLanes=":B1_14_0 B6B1_0 B6B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_8_0 :B1_8_1 :B1_10_0"/>
    <junction id=":B2_15_0" type="internal" x="354.93" y="354.11" incLanes=":B2_3_0 A1B2_0 A1B2_1" intLanes=":B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_8_1 :B2_12_0 :B2_12_1 :B2_14_0"/>
    <junction id=":B2_16_0" type="internal" x="356.56" y="344.19" incLanes=":B2_6_0 B3B2_0 B3B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_8_0 :B2_8_1 :B2_10_0 :B2_11_0 :B2_12_0 :B2_12_1"/>
    <junction id=":B2_17_0" type="internal" x="349.36" y="340.92" incLanes=":B2_10_0 C2B2_0 C2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_6_0 :B2_12_0 :B2_12_1 :B2_14_0"/>
    <junction id=":B2_18_0" type="internal" x="342.42" y="348.59" incLanes=":B2_14_0 B1B2_0 B1B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_8_0 :B2_8_1 :B2_10_0"/>
    <junction id=":B3_15_0" type="internal" x="258.95" y="349.68" incLanes=":B3_2_0 B4B3_0 B4B3_1" intLanes=":B3_4_0 :B3_4_1 :B3_6_0 :B3_7_0 :B3_8_0 :B3_8_1 :B3_12_0 :B3_12_1 :B3_14_0"/>
    <junction id=":B3_16_0" type="internal" x="258.19" y="341.81" incLanes=":B3_6_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_8_0 :B3_8_1 :B3_10_0 :B3_11_0 :B3_12_0 :B3_12_1"/>
    <junction id=":B3_17_0" type="internal" x="248.07" y="339.64" incLanes=":B3_10_0 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_4_1 :B3_6_0 :B3_12_0 :B3_12_1 :B3_14_0"/>
    <junction id=":B3_18_0" type="internal" x="249.54" y="353.23" incLanes=":B3_14_0 A1B3_0 A1B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_8_0 :B3_8_1 :B3_10_0"/>
    <junction id=":B4_15_0" type="internal" x="205.39" y="267.89" incLanes=":B4_2_0 B5B4_0 B5B4_1" intLanes=":B4_4_0 :B4_4_1 :B4_6_0 :B4_7_0 :B4_8_0 :B4_8_1 :B4_12_0 :B4_12_1 :B4_14_0"/>
    <junction id=":B4_16_0" type="internal" x="211.83" y="263.30" incLanes=":B4_6_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_2_0 :B4_8_0 :B4_8_1 :B4_10_0 :B4_11_0 :B4_12_0 :B4_12_1"/>
    <junction id=":B4_17_0" type="internal" x="208.65" y="253.46" incLanes=":B4_10_0 B3B4_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_4_1 :B4_6_0 :B4_12_0 :B4_12_1 :B4_14_0"/>
    <junction id=":B4_18_0" type="internal" x="197.62" y="261.52" incLanes=":B4_14_0 A1B4_0 A1B4_1" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_4_1 :B4_8_0 :B4_8_1 :B4_10_0"/>
    <junction id=":B5_15_0" type="internal" x="256.64" y="183.90" incLanes=":B5_3_0 C5B5_0 C5B5_1" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_13_0 :B5_14_0"/>
    <junction id=":B5_16_0" type="internal" x="263.58" y="176.22" incLanes=":B5_7_0 B4B5_0 B4B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_9_0 :B5_9_1 :B5_11_0 :B5_12_0 :B5_13_0"/>
    <junction id=":B5_17_0" type="internal" x="251.07" y="170.70" incLanes=":B5_11_0 A1B5_0 A1B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_5_0 :B5_5_1 :B5_7_0 :B5_13_0 :B5_14_0"/>
    <junction id=":B5_18_0" type="internal" x="249.44" y="180.62" incLanes=":B5_14_0 B6B5_0 B6B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_9_0 :B5_9_1 :B5_11_0"/>
    <junction id=":B6_15_0" type="internal" x="357.93" y="185.17" incLanes=":B6_3_0 B5B6_0 B5B6_1" intLanes=":B6_5_0 :B6_5_1 :B6_7_0 :B6_8_0 :B6_9_0 :B6_12_0 :B6_12_1 :B6_14_0"/>
    <junction id=":B6_16_0" type="internal" x="356.46" y="171.58" incLanes=":B6_7_0 A1B6_0 A1B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_9_0 :B6_10_0 :B6_11_0 :B6_12_0 :B6_12_1"/>
    <junction id=":B6_17_0" type="internal" x="347.05" y="175.13" incLanes=":B6_10_0 B1B6_0 B1B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_5_0 :B6_5_1 :B6_7_0 :B6_12_0 :B6_12_1 :B6_14_0"/>
    <junction id=":B6_18_0" type="internal" x="347.81" y="183.00" incLanes=":B6_14_0 C6B6_0 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_9_0 :B6_10_0"/>
    <junction id=":C1_15_0" type="internal" x="509.38" y="263.29" incLanes=":C1_3_0 B1C1_0 B1C1_1" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_12_0 :C1_12_1 :C1_14_0"/>
    <junction id=":C1_16_0" type="internal" x="501.61" y="256.92" incLanes=":C1_6_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_8_0 :C1_8_1 :C1_10_0 :C1_11_0 :C1_12_0 :C1_12_1"/>
    <junction id=":C1_17_0" type="internal" x="495.17" y="261.51" incLanes=":C1_10_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_6_0 :C1_12_0 :C1_12_1 :C1_14_0"/>
    <junction id=":C1_18_0" type="internal" x="498.35" y="271.35" incLanes=":C1_14_0 C6C1_0 C6C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_8_0 :C1_8_1 :C1_10_0"/>
    <junction id=":C2_15_0" type="internal" x="405.43" y="441.58" incLanes=":C2_3_0 B2C2_0 B2C2_1" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_12_0 :C2_12_1 :C2_14_0"/>
    <junction id=":C2_16_0" type="internal" x="407.06" y="431.66" incLanes=":C2_6_0 C3C2_0 C3C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_8_0 :C2_8_1 :C2_10_0 :C2_11_0 :C2_12_0 :C2_12_1"/>
    <junction id=":C2_17_0" type="internal" x="399.86" y="428.38" incLanes=":C2_10_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_6_0 :C2_12_0 :C2_12_1 :C2_14_0"/>
    <junction id=":C2_18_0" type="internal" x="392.92" y="436.06" incLanes=":C2_14_0 C1C2_0 C1C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_8_0 :C2_8_1 :C2_10_0"/>
    <junction id=":C3_15_0" type="internal" x="208.45" y="437.15" incLanes=":C3_2_0 C4C3_0 C4C3_1" intLanes=":C3_4_0 :C3_4_1 :C3_6_0 :C3_7_0 :C3_8_0 :C3_8_1 :C3_12_0 :C3_12_1 :C3_14_0"/>
    <junction id=":C3_16_0" type="internal" x="207.69" y="429.28" incLanes=":C3_6_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_8_0 :C3_8_1 :C3_10_0 :C3_11_0 :C3_12_0 :C3_12_1"/>
    <junction id=":C3_17_0" type="internal" x="197.57" y="427.11" incLanes=":C3_10_0 C2C3_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_12_0 :C3_12_1 :C3_14_0"/>
    <junction id=":C3_18_0" type="internal" x="199.04" y="440.70" incLanes=":C3_14_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_8_0 :C3_8_1 :C3_10_0"/>
    <junction id=":C4_15_0" type="internal" x="104.39" y="267.89" incLanes=":C4_2_0 C5C4_0 C5C4_1" intLanes=":C4_4_0 :C4_4_1 :C4_6_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_12_0 :C4_12_1 :C4_14_0"/>
    <junction id=":C4_16_0" type="internal" x="110.83" y="263.30" incLanes=":C4_6_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_8_0 :C4_8_1 :C4_10_0 :C4_11_0 :C4_12_0 :C4_12_1"/>
    <junction id=":C4_17_0" type="internal" x="107.65" y="253.46" incLanes=":C4_10_0 C3C4_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_4_1 :C4_6_0 :C4_12_0 :C4_12_1 :C4_14_0"/>
    <junction id=":C4_18_0" type="internal" x="96.62" y="261.52" incLanes=":C4_14_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_8_0 :C4_8_1 :C4_10_0"/>
    <junction id=":C5_15_0" type="internal" x="206.14" y="96.43" incLanes=":C5_3_0 D5C5_0 D5C5_1" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_13_0 :C5_14_0"/>
    <junction id=":C5_16_0" type="internal" x="213.08" y="88.75" incLanes=":C5_7_0 C4C5_0 C4C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_9_0 :C5_9_1 :C5_11_0 :C5_12_0 :C5_13_0"/>
    <junction id=":C5_17_0" type="internal" x="200.57" y="83.23" incLanes=":C5_11_0 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_5_0 :C5_5_1 :C5_7_0 :C5_13_0 :C5_14_0"/>
    <junction id=":C5_18_0" type="internal" x="198.94" y="93.15" incLanes=":C5_14_0 C6C5_0 C6C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_9_0 :C5_9_1 :C5_11_0"/>
    <junction id=":C6_15_0" type="internal" x="408.43" y="97.70" incLanes=":C6_3_0 C5C6_0 C5C6_1" intLanes=":C6_5_0 :C6_5_1 :C6_7_0 :C6_8_0 :C6_9_0 :C6_12_0 :C6_12_1 :C6_14_0"/>
    <junction id=":C6_16_0" type="internal" x="406.96" y="84.11" incLanes=":C6_7_0 B6C6_0 B6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_9_0 :C6_10_0 :C6_11_0 :C6_12_0 :C6_12_1"/>
    <junction id=":C6_17_0" type="internal" x="397.55" y="87.66" incLanes=":C6_10_0 C1C6_0 C1C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_5_0 :C6_5_1 :C6_7_0 :C6_12_0 :C6_12_1 :C6_14_0"/>
    <junction id=":C6_18_0" type="internal" x="398.31" y="95.54" incLanes=":C6_14_0 D6C6_0 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_9_0 :C6_10_0"/>
    <junction id=":D1_9_0" type="internal" x="602.61" y="256.92" incLanes=":D1_2_0 D2D1_0 D2D1_1" intLanes=":D1_5_0 :D1_7_0 :D1_7_1"/>
    <junction id=":D2_9_0" type="internal" x="457.56" y="519.13" incLanes=":D2_2_0 D3D2_0 D3D2_1" intLanes=":D2_5_0 :D2_7_0 :D2_7_1"/>
    <junction id=":D3_9_0" type="internal" x="157.95" y="524.62" incLanes=":D3_2_0 D4D3_0 D4D3_1" intLanes=":D3_5_0 :D3_7_0 :D3_7_1"/>
    <junction id=":D4_9_0" type="internal" x="3.39" y="267.89" incLanes=":D4_2_0 D5D4_0 D5D4_1" intLanes=":D4_5_0 :D4_7_0 :D4_7_1"/>
    <junction id=":D5_9_0" type="internal" x="148.44" y="5.68" incLanes=":D5_8_0 D6D5_0 D6D5_1" intLanes=":D5_2_0 :D5_4_0 :D5_4_1"/>
    <junction id=":D6_9_0" type="internal" x="448.05" y="0.19" incLanes=":D6_5_0 D1D6_0 D1D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_8_0"/>

    <connection from="A1B1" to="B1B6" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="r" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_1" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="l" state="o"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="r" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_1" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="l" state="o"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="O"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_1" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="l" state="o"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="s" state="O"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_4_1" tl="B4" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B4" to="B4B5" fromLane="1" toLane="1" via=":B4_6_0" tl="B4" linkIndex="6" dir="l" state="o"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="A1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="O"/>
    <connection from="A1B5" to="B5B6" fromLane="1" toLane="1" via=":B5_3_0" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="A1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_11_0" tl="B6" linkIndex="11" dir="r" state="O"/>
    <connection from="A1B6" to="B6C6" fromLane="0" toLane="0" via=":B6_12_0" tl="B6" linkIndex="12" dir="s" state="O"/>
    <connection from="A1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_12_1" tl="B6" linkIndex="13" dir="s" state="O"/>
    <connection from="A1B6" to="B6B1" fromLane="1" toLane="1" via=":B6_14_0" tl="B6" linkIndex="14" dir="l" state="o"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_6_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_7_0" dir="R" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_8_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_8_1" dir="s" state="M"/>
    <connection from="B1A1" to="A1B5" fromLane="1" toLane="1" via=":A1_10_0" dir="L" state="M"/>
    <connection from="B1A1" to="A1B6" fromLane="1" toLane="1" via=":A1_11_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="L" state="o"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="l" state="o"/>
    <connection from="B1B6" to="B6A1" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="R" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_1" tl="B6" linkIndex="2" dir="R" state="o"/>
    <connection from="B1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" tl="B6" linkIndex="3" dir="l" state="o"/>
    <connection from="B1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="r" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="s" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_1" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="l" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" dir="s" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_2_1" dir="s" state="M"/>
    <connection from="B2A1" to="A1B6" fromLane="1" toLane="1" via=":A1_4_0" dir="L" state="M"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_5_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="r" state="o"/>
    <connection from="B2B1" to="B1B6" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="R" state="o"/>
    <connection from="B2B1" to="B1B6" fromLane="1" toLane="1" via=":B1_12_1" tl="B1" linkIndex="13" dir="R" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_14_0" tl="B1" linkIndex="14" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="L" state="o"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="s" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_1" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="l" state="o"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_30_0" dir="r" state="M"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_31_0" dir="R" state="M"/>
    <connection from="B3A1" to="A1B6" fromLane="0" toLane="0" via=":A1_32_0" dir="s" state="M"/>
    <connection from="B3A1" to="A1B6" fromLane="1" toLane="1" via=":A1_32_1" dir="s" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_34_0" dir="L" state="M"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_35_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="R" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_12_1" tl="B2" linkIndex="13" dir="R" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_14_0" tl="B2" linkIndex="14" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="L" state="o"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_1" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="l" state="o"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_24_0" dir="r" state="M"/>
    <connection from="B4A1" to="A1B6" fromLane="0" toLane="0" via=":A1_25_0" dir="R" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_26_0" dir="s" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_26_1" dir="s" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_28_0" dir="L" state="M"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_29_0" dir="l" state="M"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="R" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_8_1" tl="B3" linkIndex="9" dir="R" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_12_0" tl="B5" linkIndex="12" dir="r" state="o"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_13_0" tl="B5" linkIndex="13" dir="L" state="o"/>
    <connection from="B4B5" to="B5A1" fromLane="1" toLane="1" via=":B5_14_0" tl="B5" linkIndex="14" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_1" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="l" state="o"/>
    <connection from="B5A1" to="A1B6" fromLane="0" toLane="0" via=":A1_18_0" dir="r" state="M"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_19_0" dir="R" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_20_0" dir="s" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="1" via=":A1_20_1" dir="s" state="M"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_22_0" dir="L" state="M"/>
    <connection from="B5A1" to="A1B4" fromLane="1" toLane="1" via=":A1_23_0" dir="l" state="M"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="r" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="R" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_8_1" tl="B4" linkIndex="9" dir="R" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_10_0" tl="B4" linkIndex="10" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_8_0" tl="B6" linkIndex="8" dir="r" state="o"/>
    <connection from="B5B6" to="B6B1" fromLane="1" toLane="1" via=":B6_9_0" tl="B6" linkIndex="9" dir="L" state="o"/>
    <connection from="B5B6" to="B6A1" fromLane="1" toLane="1" via=":B6_10_0" tl="B6" linkIndex="10" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="B6A1" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="M"/>
    <connection from="B6A1" to="A1B2" fromLane="0" toLane="0" via=":A1_13_0" dir="R" state="M"/>
    <connection from="B6A1" to="A1B3" fromLane="0" toLane="0" via=":A1_14_0" dir="s" state="M"/>
    <connection from="B6A1" to="A1B3" fromLane="1" toLane="1" via=":A1_14_1" dir="s" state="M"/>
    <connection from="B6A1" to="A1B4" fromLane="1" toLane="1" via=":A1_16_0" dir="L" state="M"/>
    <connection from="B6A1" to="A1B5" fromLane="1" toLane="1" via=":A1_17_0" dir="l" state="M"/>
    <connection from="B6B1" to="B1C1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="B6B1" to="B1B2" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="L" state="o"/>
    <connection from="B6B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="B6B5" to="B5A1" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="r" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="R" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_5_1" tl="B5" linkIndex="6" dir="R" state="o"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_7_0" tl="B5" linkIndex="7" dir="l" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_11_0" tl="C6" linkIndex="11" dir="r" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_12_0" tl="C6" linkIndex="12" dir="s" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_12_1" tl="C6" linkIndex="13" dir="s" state="O"/>
    <connection from="B6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_14_0" tl="C6" linkIndex="14" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="C1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_1" tl="C6" linkIndex="2" dir="R" state="o"/>
    <connection from="C1C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="l" state="o"/>
    <connection from="C1D1" to="D1D6" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1D1" to="D1D6" fromLane="1" toLane="1" via=":D1_3_1" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="r" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="R" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="1" toLane="1" via=":C1_12_1" tl="C1" linkIndex="13" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_14_0" tl="C1" linkIndex="14" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_3_1" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="r" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="s" state="O"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_12_1" tl="B3" linkIndex="13" dir="s" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_14_0" tl="B3" linkIndex="14" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="R" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_12_1" tl="C2" linkIndex="13" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_14_0" tl="C2" linkIndex="14" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_3_1" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="r" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_12_0" tl="B4" linkIndex="12" dir="s" state="O"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_12_1" tl="B4" linkIndex="13" dir="s" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_14_0" tl="B4" linkIndex="14" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="R" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_8_1" tl="C3" linkIndex="9" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_10_0" tl="C3" linkIndex="10" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_12_0" tl="C5" linkIndex="12" dir="r" state="o"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_13_0" tl="C5" linkIndex="13" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_14_0" tl="C5" linkIndex="14" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_3_1" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_8_0" tl="B5" linkIndex="8" dir="r" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_9_0" tl="B5" linkIndex="9" dir="s" state="O"/>
    <connection from="C5B5" to="B5A1" fromLane="1" toLane="1" via=":B5_9_1" tl="B5" linkIndex="10" dir="s" state="O"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="R" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_8_1" tl="C4" linkIndex="9" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_10_0" tl="C4" linkIndex="10" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_8_0" tl="C6" linkIndex="8" dir="r" state="o"/>
    <connection from="C5C6" to="C6C1" fromLane="1" toLane="1" via=":C6_9_0" tl="C6" linkIndex="9" dir="L" state="o"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_10_0" tl="C6" linkIndex="10" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_0_1" tl="D5" linkIndex="1" dir="r" state="o"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_2_0" tl="D5" linkIndex="2" dir="l" state="o"/>
    <connection from="C6B6" to="B6B1" fromLane="0" toLane="0" via=":B6_4_0" tl="B6" linkIndex="4" dir="r" state="O"/>
    <connection from="C6B6" to="B6A1" fromLane="0" toLane="0" via=":B6_5_0" tl="B6" linkIndex="5" dir="s" state="O"/>
    <connection from="C6B6" to="B6A1" fromLane="1" toLane="1" via=":B6_5_1" tl="B6" linkIndex="6" dir="s" state="O"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_7_0" tl="B6" linkIndex="7" dir="l" state="o"/>
    <connection from="C6C1" to="C1D1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="C6C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="L" state="o"/>
    <connection from="C6C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="r" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="R" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_5_1" tl="C5" linkIndex="6" dir="R" state="o"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_6_0" tl="D6" linkIndex="6" dir="r" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_6_1" tl="D6" linkIndex="7" dir="r" state="o"/>
    <connection from="C6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_8_0" tl="D6" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="D1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="L" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_0_1" tl="D2" linkIndex="1" dir="L" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="R" state="O"/>
    <connection from="D1D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="R" state="O"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="O"/>
    <connection from="D2D1" to="D1D6" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="R" state="O"/>
    <connection from="D2D1" to="D1D6" fromLane="1" toLane="1" via=":D1_7_1" tl="D1" linkIndex="8" dir="R" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="L" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_0_1" tl="D3" linkIndex="1" dir="L" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="r" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_12_1" tl="C3" linkIndex="13" dir="s" state="O"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_14_0" tl="C3" linkIndex="14" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="R" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_1" tl="D2" linkIndex="8" dir="R" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="L" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_0_1" tl="D4" linkIndex="1" dir="L" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="r" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_12_1" tl="C4" linkIndex="13" dir="s" state="O"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_14_0" tl="C4" linkIndex="14" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="R" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_1" tl="D3" linkIndex="8" dir="R" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_6_0" tl="D5" linkIndex="6" dir="L" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_6_1" tl="D5" linkIndex="7" dir="L" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_8_0" tl="D5" linkIndex="8" dir="l" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_8_0" tl="C5" linkIndex="8" dir="r" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_9_0" tl="C5" linkIndex="9" dir="s" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_9_1" tl="C5" linkIndex="10" dir="s" state="O"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_7_0" tl="D4" linkIndex="7" dir="R" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_7_1" tl="D4" linkIndex="8" dir="R" state="O"/>
    <connection from="D5D6" to="D6D1" fromLane="0" toLane="0" via=":D6_3_0" tl="D6" linkIndex="3" dir="L" state="O"/>
    <connection from="D5D6" to="D6D1" fromLane="1" toLane="1" via=":D6_3_1" tl="D6" linkIndex="4" dir="L" state="O"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_0" tl="D6" linkIndex="5" dir="l" state="o"/>
    <connection from="D6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_4_0" tl="C6" linkIndex="4" dir="r" state="O"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="s" state="O"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_5_1" tl="C6" linkIndex="6" dir="s" state="O"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_7_0" tl="C6" linkIndex="7" dir="l" state="o"/>
    <connection from="D6D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="L" state="O"/>
    <connection from="D6D1" to="D1D2" fromLane="1" toLane="1" via=":D1_0_1" tl="D1" linkIndex="1" dir="L" state="O"/>
    <connection from="D6D1" to="D1C1" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_3_0" tl="D5" linkIndex="3" dir="r" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_4_0" tl="D5" linkIndex="4" dir="R" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_4_1" tl="D5" linkIndex="5" dir="R" state="O"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_10" to="A1B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_11" to="A1B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_18" to="A1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_22" to="A1B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_23" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_24" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_25" to="A1B6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_28" to="A1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_29" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_30" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_31" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_32" to="A1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_32" to="A1B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_34" to="A1B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A1_35" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B6" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_7" to="B1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_10" to="B1B2" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_12" to="B1B6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_12" to="B1B6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B1_14" to="B1C1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_10" to="B2B3" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_11" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B2_14" to="B2C2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_6" to="B3B4" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_7" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_12" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_12" to="B3A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_14" to="B3B2" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="1" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_6" to="B4B5" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_7" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_11" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_12" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_12" to="B4A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_14" to="B4B3" fromLane="0" toLane="1" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="1" via=":B5_15_0" dir="l" state="m"/>
    <connection from=":B5_15" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B5_7" to="B5C5" fromLane="0" toLane="1" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_8" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_9" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_9" to="B5A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B4" fromLane="0" toLane="1" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_13" to="B5B6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B5_14" to="B5A1" fromLane="0" toLane="1" via=":B5_18_0" dir="l" state="m"/>
    <connection from=":B5_18" to="B5A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_15_0" dir="l" state="m"/>
    <connection from=":B6_15" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_5" to="B6A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_7" to="B6B5" fromLane="0" toLane="1" via=":B6_16_0" dir="l" state="m"/>
    <connection from=":B6_16" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_9" to="B6B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B6_10" to="B6A1" fromLane="0" toLane="1" via=":B6_17_0" dir="l" state="m"/>
    <connection from=":B6_17" to="B6A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_11" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_12" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_12" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_14" to="B6B1" fromLane="0" toLane="1" via=":B6_18_0" dir="l" state="m"/>
    <connection from=":B6_18" to="B6B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C6" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_7" to="C1C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_12" to="C1C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_12" to="C1C6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_6" to="C4C5" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_12" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_12" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_14" to="C4C3" fromLane="0" toLane="1" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="1" via=":C5_15_0" dir="l" state="m"/>
    <connection from=":C5_15" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_8" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C4" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_13" to="C5C6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_14" to="C5B5" fromLane="0" toLane="1" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" via=":C6_15_0" dir="l" state="m"/>
    <connection from=":C6_15" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_7" to="C6C5" fromLane="0" toLane="1" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_8" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_9" to="C6C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C6_10" to="C6B6" fromLane="0" toLane="1" via=":C6_17_0" dir="l" state="m"/>
    <connection from=":C6_17" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_11" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_12" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_12" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_14" to="C6C1" fromLane="0" toLane="1" via=":C6_18_0" dir="l" state="m"/>
    <connection from=":C6_18" to="C6C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D1_2" to="D1C1" fromLane="0" toLane="1" via=":D1_9_0" dir="l" state="m"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_7" to="D1D6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D2_2" to="D2C2" fromLane="0" toLane="1" via=":D2_9_0" dir="l" state="m"/>
    <connection from=":D2_9" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="1" via=":D3_9_0" dir="l" state="m"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_5" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="1" via=":D4_9_0" dir="l" state="m"/>
    <connection from=":D4_9" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D4_5" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_0" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_0" to="D5D4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D5_2" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_3" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_4" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_4" to="D5D4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_6" to="D5D6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_6" to="D5D6" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D5_8" to="D5C5" fromLane="0" toLane="1" via=":D5_9_0" dir="l" state="m"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D6_3" to="D6D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D6_3" to="D6D1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="1" via=":D6_9_0" dir="l" state="m"/>
    <connection from=":D6_9" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_6" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_6" to="D6D5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D6_8" to="D6D1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
