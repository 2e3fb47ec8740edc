<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="1163.06,1136.26" convBoundary="0.00,0.00,1695.60,1686.67" origBoundary="-1163.06,-1136.26,532.54,550.42" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="6.19" length="9.22" width="3.30" shape="1170.06,1140.66 1167.50,1140.08 1165.53,1140.52 1164.15,1141.97 1163.35,1144.42"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.00" length="18.79" width="3.30" shape="1170.06,1140.66 1166.19,1138.65 1162.84,1135.74 1160.00,1131.93 1157.69,1127.22"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="8.14" length="17.13" width="3.30" shape="1170.06,1140.66 1166.33,1138.44 1164.63,1135.37 1164.96,1131.44 1167.33,1126.66"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="6.63" length="10.95" width="3.30" shape="1170.10,1128.46 1168.47,1131.64 1168.11,1134.22 1169.03,1136.20 1171.23,1137.57"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.00" length="17.42" width="3.30" shape="1170.10,1128.46 1168.01,1132.03 1166.02,1136.16 1164.38,1140.44 1163.35,1144.42"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="7.46" length="17.90" width="3.30" shape="1170.10,1128.46 1166.55,1132.64 1163.30,1133.83 1160.35,1132.03 1157.69,1127.22"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="5.63" length="9.49" width="3.30" shape="1160.76,1126.00 1162.17,1128.55 1163.73,1129.51 1165.45,1128.88 1167.33,1126.66"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="12.62" length="16.05" width="3.30" shape="1160.76,1126.00 1162.75,1130.09 1165.16,1133.38 1167.98,1135.87 1171.23,1137.57"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="13.00" length="18.75" width="3.30" shape="1160.76,1126.00 1162.06,1130.15 1163.06,1135.11 1163.56,1140.12 1163.35,1144.42"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="13.00" length="16.98" width="3.30" shape="1160.10,1143.87 1160.34,1139.85 1159.90,1135.44 1158.96,1131.09 1157.69,1127.22"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="13.00" length="18.76" width="3.30" shape="1160.10,1143.87 1161.20,1139.69 1163.01,1134.99 1165.17,1130.42 1167.33,1126.66"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="7.79" length="15.33" width="3.30" shape="1160.10,1143.87 1161.42,1139.78 1163.72,1137.36 1166.98,1136.63 1171.23,1137.57"/>
    </edge>
    <edge id=":1089_0" function="internal">
        <lane id=":1089_0_0" index="0" speed="6.87" length="9.56" width="3.30" shape="570.55,415.62 568.27,414.64 566.13,414.63 564.12,415.59 562.24,417.54"/>
    </edge>
    <edge id=":1089_1" function="internal">
        <lane id=":1089_1_0" index="0" speed="13.00" length="14.64" width="3.30" shape="570.55,415.62 558.14,407.86"/>
    </edge>
    <edge id=":1089_2" function="internal">
        <lane id=":1089_2_0" index="0" speed="13.00" length="14.66" width="3.30" shape="559.88,405.05 572.31,412.83"/>
    </edge>
    <edge id=":1089_3" function="internal">
        <lane id=":1089_3_0" index="0" speed="7.93" length="14.79" width="3.30" shape="559.88,405.05 563.02,407.69 564.46,410.65 564.20,413.94 562.24,417.54"/>
    </edge>
    <edge id=":1089_4" function="internal">
        <lane id=":1089_4_0" index="0" speed="6.36" length="9.13" width="3.30" shape="559.59,415.56 560.81,413.34 560.97,411.31 560.08,409.49 558.14,407.86"/>
    </edge>
    <edge id=":1089_5" function="internal">
        <lane id=":1089_5_0" index="0" speed="8.35" length="14.58" width="3.30" shape="559.59,415.56 562.44,412.65 565.50,411.23 568.79,411.29 572.31,412.83"/>
    </edge>
    <edge id=":1093_0" function="internal">
        <lane id=":1093_0_0" index="0" speed="13.00" length="18.03" width="3.30" shape="294.47,1131.70 290.32,1132.18 285.54,1131.93 280.79,1131.15 276.69,1130.05"/>
    </edge>
    <edge id=":1093_1" function="internal">
        <lane id=":1093_1_0" index="0" speed="8.93" length="17.07" width="3.30" shape="294.47,1131.70 290.57,1131.91 287.26,1130.41 284.55,1127.22 282.42,1122.32"/>
    </edge>
    <edge id=":1093_2" function="internal">
        <lane id=":1093_2_0" index="0" speed="7.58" length="12.02" width="3.30" shape="285.57,1121.32 287.09,1124.97 288.95,1127.38 291.14,1128.56 293.67,1128.50"/>
    </edge>
    <edge id=":1093_3" function="internal">
        <lane id=":1093_3_0" index="0" speed="7.46" length="18.06" width="3.30" shape="285.57,1121.32 286.58,1126.78 285.43,1130.06 282.14,1131.15 276.69,1130.05"/>
    </edge>
    <edge id=":1093_4" function="internal">
        <lane id=":1093_4_0" index="0" speed="5.61" length="9.52" width="3.30" shape="277.74,1126.92 280.62,1127.50 282.35,1126.93 282.95,1125.20 282.42,1122.32"/>
    </edge>
    <edge id=":1093_5" function="internal">
        <lane id=":1093_5_0" index="0" speed="13.00" length="16.18" width="3.30" shape="277.74,1126.92 281.55,1128.01 285.66,1128.77 289.80,1128.99 293.67,1128.50"/>
    </edge>
    <edge id=":1104_0" function="internal">
        <lane id=":1104_0_0" index="0" speed="8.33" length="13.51" width="3.30" shape="445.59,347.37 444.28,342.94 442.57,339.81 440.47,338.00 437.97,337.49"/>
    </edge>
    <edge id=":1104_1" function="internal">
        <lane id=":1104_1_0" index="0" speed="11.00" length="20.61" width="3.30" shape="445.59,347.37 444.93,341.48 445.74,336.48 448.02,332.38 451.77,329.18"/>
    </edge>
    <edge id=":1104_2" function="internal">
        <lane id=":1104_2_0" index="0" speed="7.50" length="19.57" width="3.30" shape="445.59,347.37 444.95,341.17 446.40,337.93 449.95,337.64 455.58,340.31"/>
    </edge>
    <edge id=":1104_3" function="internal">
        <lane id=":1104_3_0" index="0" speed="5.53" length="9.84" width="3.30" shape="453.84,343.11 451.01,341.77 449.22,341.91 448.49,343.54 448.82,346.66"/>
    </edge>
    <edge id=":1104_4" function="internal">
        <lane id=":1104_4_0" index="0" speed="13.00" length="17.04" width="3.30" shape="453.84,343.11 450.27,341.08 446.18,339.21 441.96,337.88 437.97,337.49"/>
    </edge>
    <edge id=":1104_5" function="internal">
        <lane id=":1104_5_0" index="0" speed="7.87" length="18.52" width="3.30" shape="453.84,343.11 449.09,339.37 447.17,335.81 448.06,332.41 451.77,329.18"/>
    </edge>
    <edge id=":1104_6" function="internal">
        <lane id=":1104_6_0" index="0" speed="6.25" length="11.12" width="3.30" shape="453.49,331.99 451.49,333.82 451.17,335.81 452.54,337.98 455.58,340.31"/>
    </edge>
    <edge id=":1104_7" function="internal">
        <lane id=":1104_7_0" index="0" speed="9.89" length="16.51" width="3.30" shape="453.49,331.99 450.59,334.51 448.84,337.80 448.25,341.85 448.82,346.66"/>
    </edge>
    <edge id=":1104_8" function="internal">
        <lane id=":1104_8_0" index="0" speed="13.00" length="16.61" width="3.30" shape="453.49,331.99 449.97,333.92 446.00,335.62 441.90,336.89 437.97,337.49"/>
    </edge>
    <edge id=":1104_9" function="internal">
        <lane id=":1104_9_0" index="0" speed="13.00" length="15.00" width="3.30" shape="437.79,334.20 441.48,333.67 445.05,332.57 448.49,331.03 451.77,329.18"/>
    </edge>
    <edge id=":1104_10" function="internal">
        <lane id=":1104_10_0" index="0" speed="13.00" length="19.00" width="3.30" shape="437.79,334.20 442.08,334.67 446.96,336.16 451.71,338.20 455.58,340.31"/>
    </edge>
    <edge id=":1104_11" function="internal">
        <lane id=":1104_11_0" index="0" speed="9.58" length="18.18" width="3.30" shape="437.79,334.20 441.55,334.81 444.64,337.09 447.06,341.04 448.82,346.66"/>
    </edge>
    <edge id=":1115_0" function="internal">
        <lane id=":1115_0_0" index="0" speed="6.19" length="7.44" width="3.30" shape="235.88,976.05 235.55,974.07 235.90,972.40 236.93,971.04 238.66,970.00"/>
    </edge>
    <edge id=":1115_1" function="internal">
        <lane id=":1115_1_0" index="0" speed="3.97" length="2.48" width="3.30" shape="239.95,973.04 239.38,973.38 239.03,973.84 238.92,974.39 239.03,975.05"/>
    </edge>
    <edge id=":1130_0" function="internal">
        <lane id=":1130_0_0" index="0" speed="8.24" length="10.60" width="3.30" shape="1354.82,1558.33 1353.74,1556.13 1352.01,1554.46 1349.62,1553.33 1346.57,1552.74"/>
    </edge>
    <edge id=":1130_1" function="internal">
        <lane id=":1130_1_0" index="0" speed="13.00" length="16.77" width="3.30" shape="1354.82,1558.33 1353.85,1554.42 1353.12,1550.13 1352.59,1545.80 1352.25,1541.78"/>
    </edge>
    <edge id=":1130_2" function="internal">
        <lane id=":1130_2_0" index="0" speed="10.07" length="16.60" width="3.30" shape="1354.82,1558.33 1354.44,1554.79 1355.45,1551.27 1357.84,1547.77 1361.62,1544.28"/>
    </edge>
    <edge id=":1130_3" function="internal">
        <lane id=":1130_3_0" index="0" speed="8.85" length="12.63" width="3.30" shape="1363.65,1546.89 1360.61,1549.63 1358.65,1552.29 1357.77,1554.87 1357.98,1557.37"/>
    </edge>
    <edge id=":1130_4" function="internal">
        <lane id=":1130_4_0" index="0" speed="13.00" length="18.33" width="3.30" shape="1363.65,1546.89 1360.02,1549.16 1355.50,1551.14 1350.79,1552.46 1346.57,1552.74"/>
    </edge>
    <edge id=":1130_5" function="internal">
        <lane id=":1130_5_0" index="0" speed="7.47" length="17.71" width="3.30" shape="1363.65,1546.89 1359.00,1549.63 1355.55,1549.70 1353.30,1547.08 1352.25,1541.78"/>
    </edge>
    <edge id=":1130_6" function="internal">
        <lane id=":1130_6_0" index="0" speed="5.64" length="9.45" width="3.30" shape="1355.54,1541.56 1356.10,1544.38 1357.30,1545.78 1359.14,1545.75 1361.62,1544.28"/>
    </edge>
    <edge id=":1130_7" function="internal">
        <lane id=":1130_7_0" index="0" speed="13.00" length="16.03" width="3.30" shape="1355.54,1541.56 1355.86,1545.46 1356.34,1549.54 1357.03,1553.58 1357.98,1557.37"/>
    </edge>
    <edge id=":1130_8" function="internal">
        <lane id=":1130_8_0" index="0" speed="8.24" length="16.95" width="3.30" shape="1355.54,1541.56 1355.29,1546.80 1353.71,1550.41 1350.80,1552.39 1346.57,1552.74"/>
    </edge>
    <edge id=":1130_9" function="internal">
        <lane id=":1130_9_0" index="0" speed="6.76" length="11.00" width="3.30" shape="1346.89,1549.46 1349.44,1549.19 1351.19,1547.82 1352.12,1545.35 1352.25,1541.78"/>
    </edge>
    <edge id=":1130_10" function="internal">
        <lane id=":1130_10_0" index="0" speed="13.00" length="15.93" width="3.30" shape="1346.89,1549.46 1350.74,1549.28 1354.64,1548.20 1358.36,1546.45 1361.62,1544.28"/>
    </edge>
    <edge id=":1130_11" function="internal">
        <lane id=":1130_11_0" index="0" speed="9.56" length="14.51" width="3.30" shape="1346.89,1549.46 1350.94,1550.27 1354.14,1551.86 1356.48,1554.23 1357.98,1557.37"/>
    </edge>
    <edge id=":1150_0" function="internal">
        <lane id=":1150_0_0" index="0" speed="13.00" length="18.88" width="3.30" shape="1200.17,1538.80 1195.83,1538.47 1190.75,1538.24 1185.66,1538.18 1181.31,1538.33"/>
    </edge>
    <edge id=":1150_1" function="internal">
        <lane id=":1150_1_0" index="0" speed="11.02" length="20.34" width="3.30" shape="1200.17,1538.80 1194.60,1537.63 1190.23,1535.32 1187.07,1531.86 1185.10,1527.25"/>
    </edge>
    <edge id=":1150_2" function="internal">
        <lane id=":1150_2_0" index="0" speed="7.48" length="18.90" width="3.30" shape="1200.17,1538.80 1194.37,1537.54 1191.77,1535.18 1192.36,1531.71 1196.15,1527.15"/>
    </edge>
    <edge id=":1150_3" function="internal">
        <lane id=":1150_3_0" index="0" speed="5.56" length="9.69" width="3.30" shape="1198.42,1529.54 1196.48,1531.88 1196.18,1533.66 1197.51,1534.87 1200.48,1535.51"/>
    </edge>
    <edge id=":1150_4" function="internal">
        <lane id=":1150_4_0" index="0" speed="13.00" length="19.46" width="3.30" shape="1198.42,1529.54 1194.92,1532.31 1190.38,1535.08 1185.58,1537.28 1181.31,1538.33"/>
    </edge>
    <edge id=":1150_5" function="internal">
        <lane id=":1150_5_0" index="0" speed="7.73" length="18.18" width="3.30" shape="1198.42,1529.54 1193.77,1533.02 1190.00,1533.80 1187.11,1531.87 1185.10,1527.25"/>
    </edge>
    <edge id=":1150_6" function="internal">
        <lane id=":1150_6_0" index="0" speed="6.04" length="10.53" width="3.30" shape="1188.29,1526.41 1189.43,1528.91 1191.12,1529.87 1193.36,1529.28 1196.15,1527.15"/>
    </edge>
    <edge id=":1150_7" function="internal">
        <lane id=":1150_7_0" index="0" speed="9.91" length="16.30" width="3.30" shape="1188.29,1526.41 1189.86,1530.03 1192.41,1532.76 1195.95,1534.58 1200.48,1535.51"/>
    </edge>
    <edge id=":1150_8" function="internal">
        <lane id=":1150_8_0" index="0" speed="8.08" length="16.47" width="3.30" shape="1188.29,1526.41 1188.96,1531.34 1188.02,1534.98 1185.47,1537.30 1181.31,1538.33"/>
    </edge>
    <edge id=":1150_9" function="internal">
        <lane id=":1150_9_0" index="0" speed="6.55" length="10.42" width="3.30" shape="1181.07,1535.04 1183.56,1534.38 1185.06,1532.87 1185.57,1530.49 1185.10,1527.25"/>
    </edge>
    <edge id=":1150_10" function="internal">
        <lane id=":1150_10_0" index="0" speed="13.00" length="17.27" width="3.30" shape="1181.07,1535.04 1185.02,1534.13 1189.12,1532.24 1192.97,1529.78 1196.15,1527.15"/>
    </edge>
    <edge id=":1150_11" function="internal">
        <lane id=":1150_11_0" index="0" speed="13.00" length="19.44" width="3.30" shape="1181.07,1535.04 1185.50,1534.89 1190.78,1534.96 1196.05,1535.18 1200.48,1535.51"/>
    </edge>
    <edge id=":119_0" function="internal">
        <lane id=":119_0_0" index="0" speed="10.11" length="14.43" width="3.30" shape="1017.15,1010.13 1014.43,1010.42 1011.65,1011.85 1008.80,1014.43 1005.89,1018.14"/>
    </edge>
    <edge id=":119_1" function="internal">
        <lane id=":119_1_0" index="0" speed="13.00" length="17.31" width="3.30" shape="1017.15,1010.13 1013.05,1009.94 1008.52,1010.09 1003.98,1010.45 999.89,1010.92"/>
    </edge>
    <edge id=":119_2" function="internal">
        <lane id=":119_2_0" index="0" speed="9.16" length="14.29" width="3.30" shape="1017.15,1010.13 1013.74,1009.25 1011.03,1007.39 1009.03,1004.56 1007.75,1000.75"/>
    </edge>
    <edge id=":119_3" function="internal">
        <lane id=":119_3_0" index="0" speed="7.79" length="10.13" width="3.30" shape="1010.97,1000.05 1011.89,1002.82 1013.28,1004.88 1015.15,1006.22 1017.49,1006.85"/>
    </edge>
    <edge id=":119_4" function="internal">
        <lane id=":119_4_0" index="0" speed="13.00" length="19.30" width="3.30" shape="1010.97,1000.05 1011.31,1004.23 1010.58,1008.63 1008.77,1013.27 1005.89,1018.14"/>
    </edge>
    <edge id=":119_5" function="internal">
        <lane id=":119_5_0" index="0" speed="8.66" length="17.88" width="3.30" shape="1010.97,1000.05 1011.03,1004.17 1009.20,1007.36 1005.49,1009.61 999.89,1010.92"/>
    </edge>
    <edge id=":119_6" function="internal">
        <lane id=":119_6_0" index="0" speed="7.28" length="12.28" width="3.30" shape="999.47,1007.65 1003.55,1006.76 1006.29,1005.31 1007.69,1003.31 1007.75,1000.75"/>
    </edge>
    <edge id=":119_7" function="internal">
        <lane id=":119_7_0" index="0" speed="13.00" length="18.07" width="3.30" shape="999.47,1007.65 1003.68,1007.18 1008.48,1006.81 1013.28,1006.66 1017.49,1006.85"/>
    </edge>
    <edge id=":119_8" function="internal">
        <lane id=":119_8_0" index="0" speed="7.48" length="19.07" width="3.30" shape="999.47,1007.65 1005.48,1007.58 1008.55,1009.31 1008.69,1012.83 1005.89,1018.14"/>
    </edge>
    <edge id=":119_9" function="internal">
        <lane id=":119_9_0" index="0" speed="5.55" length="9.73" width="3.30" shape="1003.17,1016.28 1004.59,1013.56 1004.52,1011.77 1002.96,1010.89 999.89,1010.92"/>
    </edge>
    <edge id=":119_10" function="internal">
        <lane id=":119_10_0" index="0" speed="13.00" length="16.61" width="3.30" shape="1003.17,1016.28 1005.72,1012.01 1007.33,1008.00 1008.01,1004.25 1007.75,1000.75"/>
    </edge>
    <edge id=":119_11" function="internal">
        <lane id=":119_11_0" index="0" speed="11.23" length="17.96" width="3.30" shape="1003.17,1016.28 1006.69,1011.86 1010.25,1008.82 1013.85,1007.15 1017.49,1006.85"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" speed="6.54" length="4.52" width="3.30" shape="1321.73,1195.72 1320.69,1196.23 1319.62,1196.47 1318.52,1196.44 1317.39,1196.14"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" speed="4.16" length="1.51" width="3.30" shape="1318.56,1193.05 1318.93,1193.15 1319.30,1193.16 1319.66,1193.08 1320.00,1192.91"/>
    </edge>
    <edge id=":1216_0" function="internal">
        <lane id=":1216_0_0" index="0" speed="6.18" length="9.47" width="3.30" shape="1450.18,1471.86 1452.03,1473.81 1452.64,1475.76 1452.01,1477.71 1450.15,1479.64"/>
    </edge>
    <edge id=":1216_1" function="internal">
        <lane id=":1216_1_0" index="0" speed="3.97" length="3.16" width="3.30" shape="1448.12,1477.04 1448.74,1476.39 1448.95,1475.74 1448.75,1475.09 1448.13,1474.44"/>
    </edge>
    <edge id=":1220_0" function="internal">
        <lane id=":1220_0_0" index="0" speed="13.00" length="17.41" width="3.30" shape="485.69,524.42 484.23,520.57 482.89,516.19 481.73,511.76 480.80,507.73"/>
    </edge>
    <edge id=":1220_1" function="internal">
        <lane id=":1220_1_0" index="0" speed="11.18" length="17.42" width="3.30" shape="485.69,524.42 484.93,521.05 485.43,517.26 487.19,513.03 490.21,508.36"/>
    </edge>
    <edge id=":1220_2" function="internal">
        <lane id=":1220_2_0" index="0" speed="10.05" length="13.95" width="3.30" shape="492.85,510.34 490.29,514.22 488.75,517.63 488.22,520.59 488.71,523.09"/>
    </edge>
    <edge id=":1220_3" function="internal">
        <lane id=":1220_3_0" index="0" speed="7.47" length="18.87" width="3.30" shape="492.85,510.34 488.77,514.63 485.40,515.62 482.74,513.33 480.80,507.73"/>
    </edge>
    <edge id=":1220_4" function="internal">
        <lane id=":1220_4_0" index="0" speed="5.56" length="9.68" width="3.30" shape="484.02,507.03 485.02,509.90 486.38,511.08 488.11,510.57 490.21,508.36"/>
    </edge>
    <edge id=":1220_5" function="internal">
        <lane id=":1220_5_0" index="0" speed="13.00" length="16.76" width="3.30" shape="484.02,507.03 484.92,510.95 486.01,515.18 487.28,519.34 488.71,523.09"/>
    </edge>
    <edge id=":1222_0" function="internal">
        <lane id=":1222_0_0" index="0" speed="13.00" length="16.62" width="3.30" shape="649.75,217.59 645.78,217.39 641.53,218.04 637.41,219.37 633.81,221.16"/>
    </edge>
    <edge id=":1222_1" function="internal">
        <lane id=":1222_1_0" index="0" speed="13.00" length="19.06" width="3.30" shape="649.75,217.59 645.49,216.57 640.56,215.06 635.71,213.36 631.64,211.71"/>
    </edge>
    <edge id=":1222_2" function="internal">
        <lane id=":1222_2_0" index="0" speed="7.64" length="15.83" width="3.30" shape="649.75,217.59 645.44,216.12 643.09,213.71 642.71,210.38 644.30,206.11"/>
    </edge>
    <edge id=":1222_3" function="internal">
        <lane id=":1222_3_0" index="0" speed="5.98" length="9.19" width="3.30" shape="647.20,207.68 646.28,210.16 646.50,212.10 647.86,213.50 650.36,214.35"/>
    </edge>
    <edge id=":1222_4" function="internal">
        <lane id=":1222_4_0" index="0" speed="13.00" length="19.13" width="3.30" shape="647.20,207.68 644.70,211.27 641.21,215.09 637.36,218.57 633.81,221.16"/>
    </edge>
    <edge id=":1222_5" function="internal">
        <lane id=":1222_5_0" index="0" speed="9.22" length="18.00" width="3.30" shape="647.20,207.68 644.43,211.24 640.92,213.10 636.65,213.26 631.64,211.71"/>
    </edge>
    <edge id=":1222_6" function="internal">
        <lane id=":1222_6_0" index="0" speed="7.91" length="12.98" width="3.30" shape="632.98,208.70 636.68,209.87 639.80,209.83 642.34,208.57 644.30,206.11"/>
    </edge>
    <edge id=":1222_7" function="internal">
        <lane id=":1222_7_0" index="0" speed="13.00" length="18.30" width="3.30" shape="632.98,208.70 636.94,210.31 641.54,211.94 646.22,213.36 650.36,214.35"/>
    </edge>
    <edge id=":1222_8" function="internal">
        <lane id=":1222_8_0" index="0" speed="7.46" length="17.77" width="3.30" shape="632.98,208.70 637.63,211.52 639.31,214.54 638.04,217.75 633.81,221.16"/>
    </edge>
    <edge id=":1222_9" function="internal">
        <lane id=":1222_9_0" index="0" speed="5.64" length="9.46" width="3.30" shape="632.08,218.35 634.33,216.53 635.01,214.82 634.11,213.21 631.64,211.71"/>
    </edge>
    <edge id=":1222_10" function="internal">
        <lane id=":1222_10_0" index="0" speed="13.00" length="17.44" width="3.30" shape="632.08,218.35 635.45,215.95 638.89,212.89 641.98,209.51 644.30,206.11"/>
    </edge>
    <edge id=":1222_11" function="internal">
        <lane id=":1222_11_0" index="0" speed="13.00" length="18.98" width="3.30" shape="632.08,218.35 636.05,216.49 640.98,215.02 646.03,214.21 650.36,214.35"/>
    </edge>
    <edge id=":1224_0" function="internal">
        <lane id=":1224_0_0" index="0" speed="6.12" length="10.09" width="3.30" shape="218.05,357.10 215.89,354.74 213.85,353.83 211.94,354.37 210.15,356.35"/>
    </edge>
    <edge id=":1224_1" function="internal">
        <lane id=":1224_1_0" index="0" speed="13.00" length="18.52" width="3.30" shape="218.05,357.10 215.28,353.82 211.70,350.37 207.83,347.26 204.22,344.94"/>
    </edge>
    <edge id=":1224_2" function="internal">
        <lane id=":1224_2_0" index="0" speed="13.00" length="19.96" width="3.30" shape="218.05,357.10 215.83,353.17 213.78,348.10 212.26,342.85 211.60,338.39"/>
    </edge>
    <edge id=":1224_3" function="internal">
        <lane id=":1224_3_0" index="0" speed="7.47" length="17.51" width="3.30" shape="218.05,357.10 215.53,352.42 215.59,348.98 218.24,346.78 223.46,345.81"/>
    </edge>
    <edge id=":1224_4" function="internal">
        <lane id=":1224_4_0" index="0" speed="5.67" length="9.42" width="3.30" shape="223.64,349.10 220.83,349.62 219.41,350.81 219.37,352.66 220.73,355.18"/>
    </edge>
    <edge id=":1224_5" function="internal">
        <lane id=":1224_5_0" index="0" speed="11.50" length="15.92" width="3.30" shape="223.64,349.10 219.36,349.74 215.68,351.16 212.61,353.36 210.15,356.35"/>
    </edge>
    <edge id=":1224_6" function="internal">
        <lane id=":1224_6_0" index="0" speed="13.00" length="19.99" width="3.30" shape="223.64,349.10 219.12,348.89 213.71,348.00 208.42,346.61 204.22,344.94"/>
    </edge>
    <edge id=":1224_7" function="internal">
        <lane id=":1224_7_0" index="0" speed="8.99" length="18.48" width="3.30" shape="223.64,349.10 218.50,348.67 214.78,346.74 212.48,343.31 211.60,338.39"/>
    </edge>
    <edge id=":1224_8" function="internal">
        <lane id=":1224_8_0" index="0" speed="7.64" length="13.06" width="3.30" shape="214.90,338.29 215.52,341.75 217.16,344.15 219.80,345.51 223.46,345.81"/>
    </edge>
    <edge id=":1224_9" function="internal">
        <lane id=":1224_9_0" index="0" speed="13.00" length="18.04" width="3.30" shape="214.90,338.29 215.46,342.46 216.77,347.08 218.61,351.53 220.73,355.18"/>
    </edge>
    <edge id=":1224_10" function="internal">
        <lane id=":1224_10_0" index="0" speed="13.00" length="18.85" width="3.30" shape="214.90,338.29 214.60,342.63 213.59,347.61 212.05,352.45 210.15,356.35"/>
    </edge>
    <edge id=":1224_11" function="internal">
        <lane id=":1224_11_0" index="0" speed="7.49" length="17.10" width="3.30" shape="214.90,338.29 214.37,343.39 212.41,346.20 209.03,346.71 204.22,344.94"/>
    </edge>
    <edge id=":1224_12" function="internal">
        <lane id=":1224_12_0" index="0" speed="5.72" length="9.35" width="3.30" shape="205.76,342.02 208.39,342.99 210.24,342.71 211.31,341.17 211.60,338.39"/>
    </edge>
    <edge id=":1224_13" function="internal">
        <lane id=":1224_13_0" index="0" speed="13.00" length="18.24" width="3.30" shape="205.76,342.02 209.69,343.64 214.40,344.89 219.21,345.66 223.46,345.81"/>
    </edge>
    <edge id=":1224_14" function="internal">
        <lane id=":1224_14_0" index="0" speed="13.00" length="20.02" width="3.30" shape="205.76,342.02 209.55,344.49 213.81,347.95 217.78,351.74 220.73,355.18"/>
    </edge>
    <edge id=":1224_15" function="internal">
        <lane id=":1224_15_0" index="0" speed="8.56" length="17.42" width="3.30" shape="205.76,342.02 209.83,344.93 211.92,348.28 212.03,352.09 210.15,356.35"/>
    </edge>
    <edge id=":1224_16" function="internal">
        <lane id=":1224_16_0" index="0" speed="7.14" length="11.77" width="3.30" shape="207.37,354.57 208.60,351.74 208.49,349.19 207.03,346.92 204.22,344.94"/>
    </edge>
    <edge id=":1224_17" function="internal">
        <lane id=":1224_17_0" index="0" speed="13.00" length="16.92" width="3.30" shape="207.37,354.57 209.19,350.97 210.55,346.77 211.38,342.43 211.60,338.39"/>
    </edge>
    <edge id=":1224_18" function="internal">
        <lane id=":1224_18_0" index="0" speed="12.54" length="19.05" width="3.30" shape="207.37,354.57 210.34,350.96 214.01,348.29 218.38,346.57 223.46,345.81"/>
    </edge>
    <edge id=":1224_19" function="internal">
        <lane id=":1224_19_0" index="0" speed="7.76" length="17.06" width="3.30" shape="207.37,354.57 210.48,351.04 213.75,349.97 217.16,351.34 220.73,355.18"/>
    </edge>
    <edge id=":1252_0" function="internal">
        <lane id=":1252_0_0" index="0" speed="13.00" length="16.35" width="3.30" shape="954.79,1555.31 950.83,1555.53 946.61,1555.60 942.40,1555.45 938.47,1555.04"/>
    </edge>
    <edge id=":1252_1" function="internal">
        <lane id=":1252_1_0" index="0" speed="7.50" length="16.96" width="3.30" shape="954.79,1555.31 949.73,1555.01 946.84,1553.19 946.11,1549.86 947.55,1545.00"/>
    </edge>
    <edge id=":1252_2" function="internal">
        <lane id=":1252_2_0" index="0" speed="5.74" length="9.33" width="3.30" shape="950.56,1546.35 949.77,1549.02 950.17,1550.86 951.76,1551.86 954.54,1552.02"/>
    </edge>
    <edge id=":1252_3" function="internal">
        <lane id=":1252_3_0" index="0" speed="9.48" length="16.08" width="3.30" shape="950.56,1546.35 948.15,1550.59 945.33,1553.45 942.10,1554.93 938.47,1555.04"/>
    </edge>
    <edge id=":1252_4" function="internal">
        <lane id=":1252_4_0" index="0" speed="8.18" length="11.77" width="3.30" shape="938.96,1551.78 941.45,1551.65 943.71,1550.48 945.74,1548.26 947.55,1545.00"/>
    </edge>
    <edge id=":1252_5" function="internal">
        <lane id=":1252_5_0" index="0" speed="13.00" length="15.61" width="3.30" shape="938.96,1551.78 942.78,1552.18 946.74,1552.32 950.70,1552.25 954.54,1552.02"/>
    </edge>
    <edge id=":1263_0" function="internal">
        <lane id=":1263_0_0" index="0" speed="5.90" length="9.23" width="3.30" shape="1571.16,1012.97 1569.94,1010.58 1568.37,1009.46 1566.44,1009.62 1564.17,1011.06"/>
    </edge>
    <edge id=":1263_1" function="internal">
        <lane id=":1263_1_0" index="0" speed="7.63" length="16.11" width="3.30" shape="1571.16,1012.97 1570.25,1008.36 1571.18,1005.08 1573.93,1003.14 1578.52,1002.52"/>
    </edge>
    <edge id=":1263_2" function="internal">
        <lane id=":1263_2_0" index="0" speed="5.97" length="9.32" width="3.30" shape="1578.50,1005.82 1575.86,1006.18 1574.27,1007.31 1573.75,1009.22 1574.28,1011.89"/>
    </edge>
    <edge id=":1263_3" function="internal">
        <lane id=":1263_3_0" index="0" speed="13.00" length="15.53" width="3.30" shape="1578.50,1005.82 1574.68,1006.16 1570.89,1007.21 1567.32,1008.87 1564.17,1011.06"/>
    </edge>
    <edge id=":1263_4" function="internal">
        <lane id=":1263_4_0" index="0" speed="13.00" length="17.80" width="3.30" shape="1562.04,1008.54 1565.52,1006.23 1569.84,1004.30 1574.37,1002.98 1578.52,1002.52"/>
    </edge>
    <edge id=":1263_5" function="internal">
        <lane id=":1263_5_0" index="0" speed="7.58" length="16.17" width="3.30" shape="1562.04,1008.54 1566.02,1006.03 1569.38,1005.75 1572.14,1007.70 1574.28,1011.89"/>
    </edge>
    <edge id=":127_0" function="internal">
        <lane id=":127_0_0" index="0" speed="6.21" length="9.42" width="3.30" shape="981.25,878.71 980.32,876.29 978.83,874.94 976.78,874.67 974.15,875.46"/>
    </edge>
    <edge id=":127_1" function="internal">
        <lane id=":127_1_0" index="0" speed="13.00" length="15.33" width="3.30" shape="981.25,878.71 980.18,875.07 978.63,871.53 976.66,868.21 974.34,865.20"/>
    </edge>
    <edge id=":127_2" function="internal">
        <lane id=":127_2_0" index="0" speed="8.07" length="15.16" width="3.30" shape="981.25,878.71 980.91,874.41 981.98,871.15 984.46,868.92 988.35,867.73"/>
    </edge>
    <edge id=":127_3" function="internal">
        <lane id=":127_3_0" index="0" speed="6.54" length="9.57" width="3.30" shape="988.83,870.99 986.42,871.74 984.89,873.17 984.24,875.26 984.47,878.01"/>
    </edge>
    <edge id=":127_4" function="internal">
        <lane id=":127_4_0" index="0" speed="13.00" length="15.39" width="3.30" shape="988.83,870.99 985.09,871.70 981.34,872.72 977.67,873.98 974.15,875.46"/>
    </edge>
    <edge id=":127_5" function="internal">
        <lane id=":127_5_0" index="0" speed="11.16" length="16.04" width="3.30" shape="988.83,870.99 985.24,870.84 981.18,869.64 977.32,867.67 974.34,865.20"/>
    </edge>
    <edge id=":127_6" function="internal">
        <lane id=":127_6_0" index="0" speed="10.09" length="13.01" width="3.30" shape="976.82,863.02 979.41,865.44 982.19,867.03 985.17,867.79 988.35,867.73"/>
    </edge>
    <edge id=":127_7" function="internal">
        <lane id=":127_7_0" index="0" speed="13.00" length="16.97" width="3.30" shape="976.82,863.02 979.26,866.26 981.48,870.10 983.29,874.14 984.47,878.01"/>
    </edge>
    <edge id=":127_8" function="internal">
        <lane id=":127_8_0" index="0" speed="7.66" length="15.74" width="3.30" shape="976.82,863.02 979.29,866.80 979.67,870.14 977.95,873.02 974.15,875.46"/>
    </edge>
    <edge id=":127_9" function="internal">
        <lane id=":127_9_0" index="0" speed="6.01" length="9.19" width="3.30" shape="972.78,872.45 975.00,871.03 976.00,869.35 975.78,867.40 974.34,865.20"/>
    </edge>
    <edge id=":127_10" function="internal">
        <lane id=":127_10_0" index="0" speed="13.00" length="16.32" width="3.30" shape="972.78,872.45 976.44,870.94 980.42,869.58 984.47,868.48 988.35,867.73"/>
    </edge>
    <edge id=":127_11" function="internal">
        <lane id=":127_11_0" index="0" speed="7.47" length="14.21" width="3.30" shape="972.78,872.45 976.14,871.97 979.76,872.98 982.81,875.11 984.47,878.01"/>
    </edge>
    <edge id=":1334_0" function="internal">
        <lane id=":1334_0_0" index="0" speed="13.00" length="0.22" width="3.30" shape="398.20,905.46 398.00,905.54"/>
    </edge>
    <edge id=":1334_1" function="internal">
        <lane id=":1334_1_0" index="0" speed="13.00" length="0.31" width="3.30" shape="396.70,902.51 396.99,902.39"/>
    </edge>
    <edge id=":141_0" function="internal">
        <lane id=":141_0_0" index="0" speed="5.63" length="9.48" width="3.30" shape="910.05,1167.77 908.77,1165.16 907.26,1164.12 905.50,1164.66 903.51,1166.77"/>
    </edge>
    <edge id=":141_1" function="internal">
        <lane id=":141_1_0" index="0" speed="11.79" length="16.77" width="3.30" shape="910.05,1167.77 908.19,1163.67 905.69,1160.39 902.54,1157.92 898.75,1156.26"/>
    </edge>
    <edge id=":141_2" function="internal">
        <lane id=":141_2_0" index="0" speed="13.00" length="22.45" width="3.30" shape="910.05,1167.77 908.62,1163.07 906.98,1156.97 905.47,1150.84 904.43,1146.04"/>
    </edge>
    <edge id=":141_3" function="internal">
        <lane id=":141_3_0" index="0" speed="13.00" length="21.90" width="3.30" shape="910.05,1167.77 909.35,1162.98 909.83,1157.21 911.32,1151.44 913.66,1146.68"/>
    </edge>
    <edge id=":141_4" function="internal">
        <lane id=":141_4_0" index="0" speed="12.74" length="19.14" width="3.30" shape="916.38,1148.54 913.83,1153.11 912.44,1157.65 912.22,1162.19 913.17,1166.71"/>
    </edge>
    <edge id=":141_5" function="internal">
        <lane id=":141_5_0" index="0" speed="13.00" length="22.32" width="3.30" shape="916.38,1148.54 903.51,1166.77"/>
    </edge>
    <edge id=":141_6" function="internal">
        <lane id=":141_6_0" index="0" speed="10.87" length="20.73" width="3.30" shape="916.38,1148.54 912.49,1153.08 908.26,1155.88 903.68,1156.94 898.75,1156.26"/>
    </edge>
    <edge id=":141_7" function="internal">
        <lane id=":141_7_0" index="0" speed="7.51" length="19.69" width="3.30" shape="916.38,1148.54 912.27,1153.29 908.90,1154.46 906.29,1152.04 904.43,1146.04"/>
    </edge>
    <edge id=":141_8" function="internal">
        <lane id=":141_8_0" index="0" speed="5.52" length="9.87" width="3.30" shape="907.67,1145.42 908.60,1148.43 909.91,1149.64 911.60,1149.06 913.66,1146.68"/>
    </edge>
    <edge id=":141_9" function="internal">
        <lane id=":141_9_0" index="0" speed="13.00" length="22.00" width="3.30" shape="907.67,1145.42 908.70,1150.15 910.17,1156.13 911.77,1162.07 913.17,1166.71"/>
    </edge>
    <edge id=":141_10" function="internal">
        <lane id=":141_10_0" index="0" speed="13.00" length="22.37" width="3.30" shape="907.67,1145.42 908.29,1151.41 907.81,1156.96 906.22,1162.08 903.51,1166.77"/>
    </edge>
    <edge id=":141_11" function="internal">
        <lane id=":141_11_0" index="0" speed="7.85" length="18.63" width="3.30" shape="907.67,1145.42 908.14,1151.49 906.81,1155.32 903.68,1156.91 898.75,1156.26"/>
    </edge>
    <edge id=":141_12" function="internal">
        <lane id=":141_12_0" index="0" speed="6.21" length="11.11" width="3.30" shape="899.71,1153.10 902.42,1153.39 904.11,1152.31 904.78,1149.86 904.43,1146.04"/>
    </edge>
    <edge id=":141_13" function="internal">
        <lane id=":141_13_0" index="0" speed="9.76" length="16.53" width="3.30" shape="899.71,1153.10 903.54,1153.60 907.14,1152.69 910.52,1150.39 913.66,1146.68"/>
    </edge>
    <edge id=":141_14" function="internal">
        <lane id=":141_14_0" index="0" speed="12.81" length="19.90" width="3.30" shape="899.71,1153.10 904.25,1155.07 908.00,1158.00 910.98,1161.88 913.17,1166.71"/>
    </edge>
    <edge id=":141_15" function="internal">
        <lane id=":141_15_0" index="0" speed="8.01" length="17.82" width="3.30" shape="899.71,1153.10 904.17,1155.24 906.29,1158.23 906.07,1162.08 903.51,1166.77"/>
    </edge>
    <edge id=":141_16" function="internal">
        <lane id=":141_16_0" index="0" speed="6.45" length="11.06" width="3.30" shape="900.84,1164.83 902.49,1161.86 902.69,1159.44 901.44,1157.57 898.75,1156.26"/>
    </edge>
    <edge id=":141_17" function="internal">
        <lane id=":141_17_0" index="0" speed="13.00" length="19.67" width="3.30" shape="900.84,1164.83 903.20,1160.73 904.58,1156.24 904.99,1151.34 904.43,1146.04"/>
    </edge>
    <edge id=":141_18" function="internal">
        <lane id=":141_18_0" index="0" speed="13.00" length="22.22" width="3.30" shape="900.84,1164.83 913.66,1146.68"/>
    </edge>
    <edge id=":141_19" function="internal">
        <lane id=":141_19_0" index="0" speed="7.46" length="17.88" width="3.30" shape="900.84,1164.83 904.60,1160.84 907.91,1159.83 910.77,1161.78 913.17,1166.71"/>
    </edge>
    <edge id=":148_0" function="internal">
        <lane id=":148_0_0" index="0" speed="8.66" length="9.87" width="3.30" shape="1227.91,840.02 1226.22,838.45 1224.15,837.47 1221.72,837.05 1218.92,837.20"/>
    </edge>
    <edge id=":148_1" function="internal">
        <lane id=":148_1_0" index="0" speed="13.00" length="13.32" width="3.30" shape="1227.91,840.02 1225.92,837.17 1224.58,834.31 1223.74,831.24 1223.24,827.77"/>
    </edge>
    <edge id=":148_2" function="internal">
        <lane id=":148_2_0" index="0" speed="13.00" length="11.45" width="3.30" shape="1226.52,827.44 1226.90,830.63 1227.50,833.10 1228.59,835.36 1230.47,837.93"/>
    </edge>
    <edge id=":148_3" function="internal">
        <lane id=":148_3_0" index="0" speed="8.08" length="13.98" width="3.30" shape="1226.52,827.44 1226.37,831.24 1225.05,834.14 1222.57,836.12 1218.92,837.20"/>
    </edge>
    <edge id=":148_4" function="internal">
        <lane id=":148_4_0" index="0" speed="6.55" length="8.82" width="3.30" shape="1218.44,833.94 1220.74,833.26 1222.31,832.00 1223.14,830.17 1223.24,827.77"/>
    </edge>
    <edge id=":148_5" function="internal">
        <lane id=":148_5_0" index="0" speed="9.96" length="13.28" width="3.30" shape="1218.44,833.94 1222.13,833.75 1225.36,834.36 1228.14,835.75 1230.47,837.93"/>
    </edge>
    <edge id=":152_0" function="internal">
        <lane id=":152_0_0" index="0" speed="6.01" length="9.18" width="3.30" shape="832.58,703.44 830.58,701.72 828.69,701.25 826.88,702.02 825.18,704.03"/>
    </edge>
    <edge id=":152_1" function="internal">
        <lane id=":152_1_0" index="0" speed="13.00" length="19.92" width="3.30" shape="832.58,703.44 829.74,699.93 826.51,695.56 823.40,691.09 820.93,687.30"/>
    </edge>
    <edge id=":152_2" function="internal">
        <lane id=":152_2_0" index="0" speed="12.07" length="19.39" width="3.30" shape="832.58,703.44 830.63,699.86 829.46,694.96 829.21,689.64 829.99,684.75"/>
    </edge>
    <edge id=":152_3" function="internal">
        <lane id=":152_3_0" index="0" speed="11.12" length="16.36" width="3.30" shape="833.15,685.72 832.13,690.40 832.11,694.55 833.09,698.18 835.07,701.27"/>
    </edge>
    <edge id=":152_4" function="internal">
        <lane id=":152_4_0" index="0" speed="13.00" length="20.00" width="3.30" shape="833.15,685.72 831.66,690.00 829.61,695.08 827.34,700.05 825.18,704.03"/>
    </edge>
    <edge id=":152_5" function="internal">
        <lane id=":152_5_0" index="0" speed="7.48" length="18.93" width="3.30" shape="833.15,685.72 830.75,691.16 827.91,693.24 824.64,691.96 820.93,687.30"/>
    </edge>
    <edge id=":152_6" function="internal">
        <lane id=":152_6_0" index="0" speed="5.55" length="9.70" width="3.30" shape="823.73,685.57 825.63,687.95 827.31,688.61 828.76,687.54 829.99,684.75"/>
    </edge>
    <edge id=":152_7" function="internal">
        <lane id=":152_7_0" index="0" speed="13.00" length="19.38" width="3.30" shape="823.73,685.57 826.15,689.28 829.15,693.60 832.27,697.82 835.07,701.27"/>
    </edge>
    <edge id=":152_8" function="internal">
        <lane id=":152_8_0" index="0" speed="11.31" length="19.16" width="3.30" shape="823.73,685.57 825.68,690.09 826.62,695.26 826.47,700.19 825.18,704.03"/>
    </edge>
    <edge id=":152_9" function="internal">
        <lane id=":152_9_0" index="0" speed="10.33" length="15.87" width="3.30" shape="822.39,702.27 823.77,698.99 823.99,695.40 823.04,691.50 820.93,687.30"/>
    </edge>
    <edge id=":152_10" function="internal">
        <lane id=":152_10_0" index="0" speed="13.00" length="19.13" width="3.30" shape="822.39,702.27 824.49,698.42 826.64,693.72 828.56,688.91 829.99,684.75"/>
    </edge>
    <edge id=":152_11" function="internal">
        <lane id=":152_11_0" index="0" speed="7.66" length="15.73" width="3.30" shape="822.39,702.27 825.30,698.83 828.39,697.51 831.64,698.33 835.07,701.27"/>
    </edge>
    <edge id=":158_0" function="internal">
        <lane id=":158_0_0" index="0" speed="5.60" length="9.53" width="3.30" shape="864.13,934.74 863.23,931.94 861.88,930.71 860.09,931.05 857.85,932.96"/>
    </edge>
    <edge id=":158_1" function="internal">
        <lane id=":158_1_0" index="0" speed="13.00" length="16.17" width="3.30" shape="864.13,934.74 863.16,930.90 861.65,926.99 859.60,923.41 857.00,920.52"/>
    </edge>
    <edge id=":158_2" function="internal">
        <lane id=":158_2_0" index="0" speed="9.60" length="17.04" width="3.30" shape="864.13,934.74 863.61,929.43 864.26,925.17 866.08,921.96 869.08,919.79"/>
    </edge>
    <edge id=":158_3" function="internal">
        <lane id=":158_3_0" index="0" speed="8.34" length="12.63" width="3.30" shape="870.45,922.80 868.45,924.33 867.27,926.73 866.92,929.99 867.38,934.12"/>
    </edge>
    <edge id=":158_4" function="internal">
        <lane id=":158_4_0" index="0" speed="13.00" length="16.28" width="3.30" shape="870.45,922.80 867.04,924.74 863.71,927.27 860.60,930.11 857.85,932.96"/>
    </edge>
    <edge id=":158_5" function="internal">
        <lane id=":158_5_0" index="0" speed="9.83" length="14.45" width="3.30" shape="870.45,922.80 867.01,923.84 863.62,923.81 860.28,922.71 857.00,920.52"/>
    </edge>
    <edge id=":158_6" function="internal">
        <lane id=":158_6_0" index="0" speed="8.54" length="10.72" width="3.30" shape="859.11,917.99 861.58,919.64 864.06,920.50 866.57,920.55 869.08,919.79"/>
    </edge>
    <edge id=":158_7" function="internal">
        <lane id=":158_7_0" index="0" speed="13.00" length="18.36" width="3.30" shape="859.11,917.99 861.89,921.17 864.33,925.42 866.23,929.98 867.38,934.12"/>
    </edge>
    <edge id=":158_8" function="internal">
        <lane id=":158_8_0" index="0" speed="8.63" length="17.19" width="3.30" shape="859.11,917.99 861.67,921.13 862.32,924.67 861.04,928.62 857.85,932.96"/>
    </edge>
    <edge id=":158_9" function="internal">
        <lane id=":158_9_0" index="0" speed="7.23" length="11.73" width="3.30" shape="855.41,930.73 857.75,927.64 858.80,924.91 858.55,922.54 857.00,920.52"/>
    </edge>
    <edge id=":158_10" function="internal">
        <lane id=":158_10_0" index="0" speed="13.00" length="17.59" width="3.30" shape="855.41,930.73 858.33,927.76 861.81,924.66 865.50,921.86 869.08,919.79"/>
    </edge>
    <edge id=":158_11" function="internal">
        <lane id=":158_11_0" index="0" speed="7.46" length="18.14" width="3.30" shape="855.41,930.73 859.67,927.10 863.09,926.46 865.65,928.80 867.38,934.12"/>
    </edge>
    <edge id=":163_0" function="internal">
        <lane id=":163_0_0" index="0" speed="13.00" length="22.84" width="3.30" shape="811.96,1305.71 807.00,1305.84 800.55,1305.51 794.14,1304.81 789.27,1303.87"/>
    </edge>
    <edge id=":163_1" function="internal">
        <lane id=":163_1_0" index="0" speed="11.16" length="21.75" width="3.30" shape="811.96,1305.71 806.14,1305.61 801.26,1303.94 797.32,1300.70 794.34,1295.88"/>
    </edge>
    <edge id=":163_2" function="internal">
        <lane id=":163_2_0" index="0" speed="7.48" length="19.17" width="3.30" shape="811.96,1305.71 805.91,1305.67 802.86,1303.88 802.83,1300.35 805.81,1295.08"/>
    </edge>
    <edge id=":163_3" function="internal">
        <lane id=":163_3_0" index="0" speed="5.54" length="9.75" width="3.30" shape="808.47,1297.02 806.96,1299.70 806.98,1301.50 808.52,1302.41 811.60,1302.43"/>
    </edge>
    <edge id=":163_4" function="internal">
        <lane id=":163_4_0" index="0" speed="11.41" length="21.86" width="3.30" shape="808.47,1297.02 804.48,1301.27 799.95,1303.83 794.88,1304.70 789.27,1303.87"/>
    </edge>
    <edge id=":163_5" function="internal">
        <lane id=":163_5_0" index="0" speed="7.91" length="19.30" width="3.30" shape="808.47,1297.02 804.43,1301.29 800.72,1302.52 797.36,1300.72 794.34,1295.88"/>
    </edge>
    <edge id=":163_6" function="internal">
        <lane id=":163_6_0" index="0" speed="6.26" length="11.53" width="3.30" shape="797.35,1294.53 799.14,1297.38 801.15,1298.43 803.37,1297.66 805.81,1295.08"/>
    </edge>
    <edge id=":163_7" function="internal">
        <lane id=":163_7_0" index="0" speed="10.07" length="17.57" width="3.30" shape="797.35,1294.53 799.76,1298.40 802.93,1301.01 806.88,1302.35 811.60,1302.43"/>
    </edge>
    <edge id=":163_8" function="internal">
        <lane id=":163_8_0" index="0" speed="7.47" length="18.71" width="3.30" shape="797.35,1294.53 799.09,1300.12 798.32,1303.54 795.05,1304.79 789.27,1303.87"/>
    </edge>
    <edge id=":163_9" function="internal">
        <lane id=":163_9_0" index="0" speed="5.57" length="9.65" width="3.30" shape="790.17,1300.69 793.15,1301.17 794.84,1300.52 795.24,1298.76 794.34,1295.88"/>
    </edge>
    <edge id=":163_10" function="internal">
        <lane id=":163_10_0" index="0" speed="10.34" length="17.81" width="3.30" shape="790.17,1300.69 794.73,1301.36 798.86,1300.65 802.55,1298.55 805.81,1295.08"/>
    </edge>
    <edge id=":163_11" function="internal">
        <lane id=":163_11_0" index="0" speed="13.00" length="21.57" width="3.30" shape="790.17,1300.69 794.85,1301.62 800.83,1302.28 806.84,1302.58 811.60,1302.43"/>
    </edge>
    <edge id=":169_0" function="internal">
        <lane id=":169_0_0" index="0" speed="6.21" length="10.80" width="3.30" shape="709.69,1106.97 707.87,1103.83 705.95,1102.29 703.94,1102.37 701.84,1104.06"/>
    </edge>
    <edge id=":169_1" function="internal">
        <lane id=":169_1_0" index="0" speed="11.30" length="20.16" width="3.30" shape="709.69,1106.97 707.91,1101.57 707.64,1096.63 708.87,1092.14 711.60,1088.10"/>
    </edge>
    <edge id=":169_2" function="internal">
        <lane id=":169_2_0" index="0" speed="7.48" length="18.91" width="3.30" shape="709.69,1106.97 707.91,1101.30 708.68,1097.87 711.99,1096.68 717.84,1097.73"/>
    </edge>
    <edge id=":169_3" function="internal">
        <lane id=":169_3_0" index="0" speed="5.55" length="9.69" width="3.30" shape="716.87,1100.88 713.88,1100.35 712.18,1100.96 711.79,1102.72 712.70,1105.62"/>
    </edge>
    <edge id=":169_4" function="internal">
        <lane id=":169_4_0" index="0" speed="10.25" length="16.31" width="3.30" shape="716.87,1100.88 712.28,1099.97 708.25,1100.20 704.76,1101.56 701.84,1104.06"/>
    </edge>
    <edge id=":169_5" function="internal">
        <lane id=":169_5_0" index="0" speed="7.82" length="18.08" width="3.30" shape="716.87,1100.88 711.57,1098.57 708.92,1095.67 708.93,1092.18 711.60,1088.10"/>
    </edge>
    <edge id=":169_6" function="internal">
        <lane id=":169_6_0" index="0" speed="6.19" length="10.77" width="3.30" shape="714.03,1090.33 712.60,1092.62 712.75,1094.62 714.50,1096.32 717.84,1097.73"/>
    </edge>
    <edge id=":169_7" function="internal">
        <lane id=":169_7_0" index="0" speed="10.21" length="16.31" width="3.30" shape="714.03,1090.33 711.89,1093.54 710.95,1097.16 711.22,1101.19 712.70,1105.62"/>
    </edge>
    <edge id=":169_8" function="internal">
        <lane id=":169_8_0" index="0" speed="13.00" length="18.37" width="3.30" shape="714.03,1090.33 701.84,1104.06"/>
    </edge>
    <edge id=":169_9" function="internal">
        <lane id=":169_9_0" index="0" speed="13.00" length="18.46" width="3.30" shape="699.34,1101.91 711.60,1088.10"/>
    </edge>
    <edge id=":169_10" function="internal">
        <lane id=":169_10_0" index="0" speed="11.34" length="20.14" width="3.30" shape="699.34,1101.91 703.01,1098.73 707.31,1096.98 712.26,1096.64 717.84,1097.73"/>
    </edge>
    <edge id=":169_11" function="internal">
        <lane id=":169_11_0" index="0" speed="7.84" length="18.06" width="3.30" shape="699.34,1101.91 703.06,1098.79 706.53,1098.38 709.74,1100.65 712.70,1105.62"/>
    </edge>
    <edge id=":199_0" function="internal">
        <lane id=":199_0_0" index="0" speed="13.00" length="15.39" width="3.30" shape="960.13,1288.45 956.42,1289.32 952.60,1290.07 948.77,1290.68 944.98,1291.15"/>
    </edge>
    <edge id=":199_1" function="internal">
        <lane id=":199_1_0" index="0" speed="8.45" length="15.02" width="3.30" shape="960.13,1288.45 956.29,1288.82 953.11,1287.79 950.58,1285.34 948.70,1281.48"/>
    </edge>
    <edge id=":199_2" function="internal">
        <lane id=":199_2_0" index="0" speed="6.99" length="9.98" width="3.30" shape="951.82,1280.42 953.08,1283.06 954.75,1284.74 956.82,1285.47 959.29,1285.25"/>
    </edge>
    <edge id=":199_3" function="internal">
        <lane id=":199_3_0" index="0" speed="7.74" length="15.38" width="3.30" shape="951.82,1280.42 952.62,1284.70 951.75,1287.92 949.20,1290.07 944.98,1291.15"/>
    </edge>
    <edge id=":199_4" function="internal">
        <lane id=":199_4_0" index="0" speed="6.12" length="9.16" width="3.30" shape="944.62,1287.87 947.14,1287.23 948.65,1285.95 949.17,1284.03 948.70,1281.48"/>
    </edge>
    <edge id=":199_5" function="internal">
        <lane id=":199_5_0" index="0" speed="13.00" length="14.91" width="3.30" shape="944.62,1287.87 948.33,1287.41 952.01,1286.83 955.66,1286.12 959.29,1285.25"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.08" length="9.17" width="3.30" shape="1144.22,1246.65 1143.83,1244.07 1142.70,1242.45 1140.84,1241.79 1138.25,1242.08"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="13.00" length="15.92" width="3.30" shape="1144.22,1246.65 1144.27,1242.76 1144.49,1238.70 1144.87,1234.65 1145.41,1230.79"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="7.66" length="14.21" width="3.30" shape="1144.22,1246.65 1145.08,1243.35 1147.34,1240.37 1150.41,1238.29 1153.72,1237.74"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="6.38" length="9.49" width="3.30" shape="1153.31,1241.01 1150.75,1241.09 1148.94,1242.05 1147.86,1243.89 1147.52,1246.62"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="13.00" length="15.18" width="3.30" shape="1153.31,1241.01 1149.54,1240.74 1145.73,1240.84 1141.95,1241.29 1138.25,1242.08"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="8.06" length="14.87" width="3.30" shape="1153.31,1241.01 1149.28,1239.93 1146.62,1237.87 1145.33,1234.82 1145.41,1230.79"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="6.53" length="9.38" width="3.30" shape="1148.67,1231.34 1148.62,1233.86 1149.45,1235.76 1151.15,1237.06 1153.72,1237.74"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="13.00" length="15.34" width="3.30" shape="1148.67,1231.34 1148.13,1235.11 1147.76,1238.96 1147.56,1242.82 1147.52,1246.62"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="10.04" length="15.53" width="3.30" shape="1148.67,1231.34 1147.37,1234.63 1144.88,1237.85 1141.68,1240.50 1138.25,1242.08"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="8.91" length="12.08" width="3.30" shape="1137.42,1238.89 1140.52,1237.70 1142.88,1235.96 1144.51,1233.66 1145.41,1230.79"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" speed="13.00" length="16.42" width="3.30" shape="1137.42,1238.89 1141.31,1238.09 1145.52,1237.61 1149.76,1237.48 1153.72,1237.74"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="7.71" length="15.51" width="3.30" shape="1137.42,1238.89 1141.80,1238.39 1144.95,1239.52 1146.86,1242.26 1147.52,1246.62"/>
    </edge>
    <edge id=":201_0" function="internal">
        <lane id=":201_0_0" index="0" speed="13.00" length="14.53" width="3.30" shape="1368.02,1004.25 1364.35,1004.39 1360.79,1004.80 1357.25,1005.42 1353.65,1006.17"/>
    </edge>
    <edge id=":201_1" function="internal">
        <lane id=":201_1_0" index="0" speed="11.90" length="15.47" width="3.30" shape="1368.02,1004.25 1364.84,1003.74 1361.66,1002.25 1358.47,999.79 1355.26,996.34"/>
    </edge>
    <edge id=":201_2" function="internal">
        <lane id=":201_2_0" index="0" speed="10.76" length="12.57" width="3.30" shape="1357.82,994.26 1360.50,997.17 1363.09,999.26 1365.60,1000.52 1368.03,1000.95"/>
    </edge>
    <edge id=":201_3" function="internal">
        <lane id=":201_3_0" index="0" speed="7.51" length="16.78" width="3.30" shape="1357.82,994.26 1360.42,998.51 1360.59,1001.91 1358.33,1004.46 1353.65,1006.17"/>
    </edge>
    <edge id=":201_4" function="internal">
        <lane id=":201_4_0" index="0" speed="5.77" length="9.30" width="3.30" shape="1352.95,1002.94 1355.55,1002.00 1356.80,1000.58 1356.70,998.70 1355.26,996.34"/>
    </edge>
    <edge id=":201_5" function="internal">
        <lane id=":201_5_0" index="0" speed="13.00" length="15.24" width="3.30" shape="1352.95,1002.94 1356.67,1002.18 1360.45,1001.54 1364.25,1001.10 1368.03,1000.95"/>
    </edge>
    <edge id=":208_0" function="internal">
        <lane id=":208_0_0" index="0" speed="5.60" length="9.54" width="3.30" shape="1388.11,1277.82 1386.14,1275.62 1384.41,1275.05 1382.92,1276.09 1381.66,1278.76"/>
    </edge>
    <edge id=":208_1" function="internal">
        <lane id=":208_1_0" index="0" speed="12.58" length="16.17" width="3.30" shape="1388.11,1277.82 1385.19,1274.21 1382.08,1271.49 1378.77,1269.69 1375.26,1268.78"/>
    </edge>
    <edge id=":208_2" function="internal">
        <lane id=":208_2_0" index="0" speed="13.00" length="18.97" width="3.30" shape="1388.11,1277.82 1385.40,1273.21 1383.72,1268.69 1383.07,1264.28 1383.45,1259.96"/>
    </edge>
    <edge id=":208_3" function="internal">
        <lane id=":208_3_0" index="0" speed="7.49" length="18.08" width="3.30" shape="1388.11,1277.82 1385.51,1272.86 1385.60,1269.34 1388.38,1267.26 1393.83,1266.63"/>
    </edge>
    <edge id=":208_4" function="internal">
        <lane id=":208_4_0" index="0" speed="5.66" length="9.64" width="3.30" shape="1393.79,1269.93 1390.91,1270.27 1389.45,1271.38 1389.42,1273.27 1390.82,1275.94"/>
    </edge>
    <edge id=":208_5" function="internal">
        <lane id=":208_5_0" index="0" speed="9.65" length="16.19" width="3.30" shape="1393.79,1269.93 1389.59,1270.43 1386.16,1272.07 1383.52,1274.85 1381.66,1278.76"/>
    </edge>
    <edge id=":208_6" function="internal">
        <lane id=":208_6_0" index="0" speed="13.00" length="18.57" width="3.30" shape="1393.79,1269.93 1389.48,1269.81 1384.51,1269.56 1379.55,1269.22 1375.26,1268.78"/>
    </edge>
    <edge id=":208_7" function="internal">
        <lane id=":208_7_0" index="0" speed="8.20" length="17.14" width="3.30" shape="1393.79,1269.93 1388.49,1269.24 1385.00,1267.35 1383.32,1264.26 1383.45,1259.96"/>
    </edge>
    <edge id=":208_8" function="internal">
        <lane id=":208_8_0" index="0" speed="6.70" length="11.05" width="3.30" shape="1386.68,1260.64 1386.66,1263.22 1387.85,1265.08 1390.24,1266.21 1393.83,1266.63"/>
    </edge>
    <edge id=":208_9" function="internal">
        <lane id=":208_9_0" index="0" speed="12.91" length="16.28" width="3.30" shape="1386.68,1260.64 1386.37,1264.28 1386.96,1268.04 1388.44,1271.93 1390.82,1275.94"/>
    </edge>
    <edge id=":208_10" function="internal">
        <lane id=":208_10_0" index="0" speed="13.00" length="18.81" width="3.30" shape="1386.68,1260.64 1385.68,1264.87 1384.37,1269.75 1382.96,1274.61 1381.66,1278.76"/>
    </edge>
    <edge id=":208_11" function="internal">
        <lane id=":208_11_0" index="0" speed="8.66" length="15.72" width="3.30" shape="1386.68,1260.64 1385.23,1264.65 1382.84,1267.34 1379.52,1268.72 1375.26,1268.78"/>
    </edge>
    <edge id=":208_12" function="internal">
        <lane id=":208_12_0" index="0" speed="7.25" length="10.71" width="3.30" shape="1375.67,1265.51 1378.57,1265.46 1380.84,1264.52 1382.46,1262.69 1383.45,1259.96"/>
    </edge>
    <edge id=":208_13" function="internal">
        <lane id=":208_13_0" index="0" speed="13.00" length="18.20" width="3.30" shape="1375.67,1265.51 1379.90,1265.94 1384.74,1266.28 1389.58,1266.51 1393.83,1266.63"/>
    </edge>
    <edge id=":208_14" function="internal">
        <lane id=":208_14_0" index="0" speed="13.00" length="18.94" width="3.30" shape="1375.67,1265.51 1379.87,1266.57 1383.80,1268.66 1387.45,1271.78 1390.82,1275.94"/>
    </edge>
    <edge id=":208_15" function="internal">
        <lane id=":208_15_0" index="0" speed="8.24" length="17.32" width="3.30" shape="1375.67,1265.51 1379.77,1266.80 1382.13,1269.44 1382.76,1273.43 1381.66,1278.76"/>
    </edge>
    <edge id=":208_16" function="internal">
        <lane id=":208_16_0" index="0" speed="6.76" length="11.25" width="3.30" shape="1378.52,1277.73 1379.33,1274.09 1379.06,1271.39 1377.70,1269.62 1375.26,1268.78"/>
    </edge>
    <edge id=":208_17" function="internal">
        <lane id=":208_17_0" index="0" speed="13.00" length="18.45" width="3.30" shape="1378.52,1277.73 1379.81,1273.63 1381.19,1268.90 1382.47,1264.13 1383.45,1259.96"/>
    </edge>
    <edge id=":208_18" function="internal">
        <lane id=":208_18_0" index="0" speed="10.78" length="20.41" width="3.30" shape="1378.52,1277.73 1380.87,1272.81 1384.20,1269.33 1388.52,1267.26 1393.83,1266.63"/>
    </edge>
    <edge id=":208_19" function="internal">
        <lane id=":208_19_0" index="0" speed="7.46" length="18.19" width="3.30" shape="1378.52,1277.73 1380.93,1272.65 1383.78,1270.65 1387.07,1271.75 1390.82,1275.94"/>
    </edge>
    <edge id=":223_0" function="internal">
        <lane id=":223_0_0" index="0" speed="13.00" length="15.97" width="3.30" shape="1147.63,1384.91 1146.74,1381.10 1146.02,1377.08 1145.52,1373.03 1145.32,1369.13"/>
    </edge>
    <edge id=":223_1" function="internal">
        <lane id=":223_1_0" index="0" speed="7.62" length="15.91" width="3.30" shape="1147.63,1384.91 1147.10,1380.35 1148.27,1377.19 1151.14,1375.45 1155.72,1375.11"/>
    </edge>
    <edge id=":223_2" function="internal">
        <lane id=":223_2_0" index="0" speed="5.96" length="9.20" width="3.30" shape="1155.50,1378.40 1152.85,1378.60 1151.19,1379.60 1150.51,1381.43 1150.82,1384.07"/>
    </edge>
    <edge id=":223_3" function="internal">
        <lane id=":223_3_0" index="0" speed="8.56" length="15.42" width="3.30" shape="1155.50,1378.40 1151.08,1377.57 1147.91,1375.74 1145.99,1372.93 1145.32,1369.13"/>
    </edge>
    <edge id=":223_4" function="internal">
        <lane id=":223_4_0" index="0" speed="7.13" length="10.39" width="3.30" shape="1148.62,1369.10 1149.09,1371.55 1150.42,1373.37 1152.64,1374.55 1155.72,1375.11"/>
    </edge>
    <edge id=":223_5" function="internal">
        <lane id=":223_5_0" index="0" speed="13.00" length="15.16" width="3.30" shape="1148.62,1369.10 1148.81,1372.87 1149.26,1376.65 1149.95,1380.39 1150.82,1384.07"/>
    </edge>
    <edge id=":353_0" function="internal">
        <lane id=":353_0_0" index="0" speed="6.55" length="8.98" width="3.30" shape="750.99,831.96 748.91,830.67 746.90,830.34 744.97,830.98 743.11,832.59"/>
    </edge>
    <edge id=":353_1" function="internal">
        <lane id=":353_1_0" index="0" speed="8.40" length="14.07" width="3.30" shape="750.99,831.96 748.38,829.11 747.14,826.08 747.28,822.87 748.78,819.47"/>
    </edge>
    <edge id=":353_2" function="internal">
        <lane id=":353_2_0" index="0" speed="6.92" length="9.26" width="3.30" shape="751.58,821.22 750.60,823.44 750.53,825.55 751.37,827.54 753.11,829.43"/>
    </edge>
    <edge id=":353_3" function="internal">
        <lane id=":353_3_0" index="0" speed="13.00" length="14.19" width="3.30" shape="751.58,821.22 749.59,824.26 747.58,827.08 745.44,829.82 743.11,832.59"/>
    </edge>
    <edge id=":353_4" function="internal">
        <lane id=":353_4_0" index="0" speed="13.00" length="13.68" width="3.30" shape="740.62,830.42 742.91,827.72 744.93,825.12 746.85,822.44 748.78,819.47"/>
    </edge>
    <edge id=":353_5" function="internal">
        <lane id=":353_5_0" index="0" speed="8.08" length="14.23" width="3.30" shape="740.62,830.42 743.56,827.88 746.62,826.87 749.80,827.38 753.11,829.43"/>
    </edge>
    <edge id=":458_0" function="internal">
        <lane id=":458_0_0" index="0" speed="13.00" length="17.39" width="3.30" shape="588.51,1246.68 584.64,1245.24 580.57,1243.13 576.78,1240.57 573.77,1237.78"/>
    </edge>
    <edge id=":458_1" function="internal">
        <lane id=":458_1_0" index="0" speed="7.53" length="16.55" width="3.30" shape="588.51,1246.68 584.04,1244.72 581.95,1242.04 582.23,1238.66 584.88,1234.56"/>
    </edge>
    <edge id=":458_2" function="internal">
        <lane id=":458_2_0" index="0" speed="5.81" length="9.27" width="3.30" shape="587.38,1236.72 585.90,1239.01 585.74,1240.91 586.91,1242.41 589.41,1243.51"/>
    </edge>
    <edge id=":458_3" function="internal">
        <lane id=":458_3_0" index="0" speed="8.10" length="16.10" width="3.30" shape="587.38,1236.72 583.82,1239.93 580.36,1241.17 577.01,1240.46 573.77,1237.78"/>
    </edge>
    <edge id=":458_4" function="internal">
        <lane id=":458_4_0" index="0" speed="6.58" length="10.22" width="3.30" shape="576.26,1235.61 578.25,1237.22 580.35,1237.58 582.56,1236.69 584.88,1234.56"/>
    </edge>
    <edge id=":458_5" function="internal">
        <lane id=":458_5_0" index="0" speed="13.00" length="15.53" width="3.30" shape="576.26,1235.61 579.02,1238.24 582.26,1240.46 585.79,1242.23 589.41,1243.51"/>
    </edge>
    <edge id=":470_0" function="internal">
        <lane id=":470_0_0" index="0" speed="6.29" length="11.66" width="3.30" shape="1586.38,1269.14 1589.84,1269.65 1591.70,1271.06 1591.94,1273.38 1590.58,1276.61"/>
    </edge>
    <edge id=":470_1" function="internal">
        <lane id=":470_1_0" index="0" speed="4.03" length="3.89" width="3.30" shape="1587.74,1274.93 1588.19,1273.86 1588.11,1273.08 1587.49,1272.61 1586.34,1272.44"/>
    </edge>
    <edge id=":472_0" function="internal">
        <lane id=":472_0_0" index="0" speed="13.00" length="16.63" width="3.30" shape="1501.92,1437.51 1498.80,1435.02 1495.72,1432.00 1492.88,1428.75 1490.47,1425.55"/>
    </edge>
    <edge id=":472_1" function="internal">
        <lane id=":472_1_0" index="0" speed="8.67" length="15.90" width="3.30" shape="1501.92,1437.51 1499.17,1434.79 1497.97,1431.54 1498.34,1427.74 1500.27,1423.41"/>
    </edge>
    <edge id=":472_2" function="internal">
        <lane id=":472_2_0" index="0" speed="7.27" length="10.87" width="3.30" shape="1503.11,1425.08 1501.71,1428.15 1501.35,1430.79 1502.05,1433.01 1503.80,1434.79"/>
    </edge>
    <edge id=":472_3" function="internal">
        <lane id=":472_3_0" index="0" speed="7.53" length="16.54" width="3.30" shape="1503.11,1425.08 1500.09,1428.90 1496.98,1430.25 1493.77,1429.13 1490.47,1425.55"/>
    </edge>
    <edge id=":472_4" function="internal">
        <lane id=":472_4_0" index="0" speed="5.82" length="9.27" width="3.30" shape="1493.18,1423.67 1495.03,1425.68 1496.83,1426.30 1498.58,1425.55 1500.27,1423.41"/>
    </edge>
    <edge id=":472_5" function="internal">
        <lane id=":472_5_0" index="0" speed="13.00" length="15.45" width="3.30" shape="1493.18,1423.67 1495.47,1426.74 1498.02,1429.71 1500.81,1432.43 1503.80,1434.79"/>
    </edge>
    <edge id=":484_0" function="internal">
        <lane id=":484_0_0" index="0" speed="5.72" length="10.24" width="3.30" shape="1342.71,1400.93 1342.11,1397.80 1340.85,1396.36 1338.94,1396.60 1336.36,1398.51"/>
    </edge>
    <edge id=":484_1" function="internal">
        <lane id=":484_1_0" index="0" speed="9.12" length="16.80" width="3.30" shape="1342.71,1400.93 1341.78,1396.51 1339.69,1393.26 1336.42,1391.18 1331.97,1390.26"/>
    </edge>
    <edge id=":484_2" function="internal">
        <lane id=":484_2_0" index="0" speed="13.00" length="18.43" width="3.30" shape="1342.71,1400.93 1342.56,1396.64 1342.67,1391.69 1343.14,1386.79 1344.06,1382.63"/>
    </edge>
    <edge id=":484_3" function="internal">
        <lane id=":484_3_0" index="0" speed="7.48" length="19.16" width="3.30" shape="1342.71,1400.93 1343.00,1394.89 1344.91,1391.92 1348.44,1392.03 1353.59,1395.21"/>
    </edge>
    <edge id=":484_4" function="internal">
        <lane id=":484_4_0" index="0" speed="5.54" length="9.75" width="3.30" shape="1351.54,1397.80 1348.92,1396.18 1347.12,1396.12 1346.15,1397.63 1346.00,1400.71"/>
    </edge>
    <edge id=":484_5" function="internal">
        <lane id=":484_5_0" index="0" speed="9.15" length="16.84" width="3.30" shape="1351.54,1397.80 1347.64,1395.51 1343.81,1394.86 1340.05,1395.86 1336.36,1398.51"/>
    </edge>
    <edge id=":484_6" function="internal">
        <lane id=":484_6_0" index="0" speed="13.00" length="21.13" width="3.30" shape="1351.54,1397.80 1347.53,1395.36 1342.16,1392.99 1336.58,1391.14 1331.97,1390.26"/>
    </edge>
    <edge id=":484_7" function="internal">
        <lane id=":484_7_0" index="0" speed="10.40" length="17.99" width="3.30" shape="1351.54,1397.80 1347.36,1393.91 1344.73,1390.09 1343.63,1386.33 1344.06,1382.63"/>
    </edge>
    <edge id=":484_8" function="internal">
        <lane id=":484_8_0" index="0" speed="9.22" length="13.98" width="3.30" shape="1347.20,1383.66 1346.96,1386.31 1347.95,1389.12 1350.16,1392.09 1353.59,1395.21"/>
    </edge>
    <edge id=":484_9" function="internal">
        <lane id=":484_9_0" index="0" speed="13.00" length="17.17" width="3.30" shape="1347.20,1383.66 1346.30,1387.63 1345.89,1392.10 1345.83,1396.61 1346.00,1400.71"/>
    </edge>
    <edge id=":484_10" function="internal">
        <lane id=":484_10_0" index="0" speed="13.00" length="18.51" width="3.30" shape="1347.20,1383.66 1345.35,1387.50 1342.55,1391.58 1339.36,1395.41 1336.36,1398.51"/>
    </edge>
    <edge id=":484_11" function="internal">
        <lane id=":484_11_0" index="0" speed="9.87" length="17.88" width="3.30" shape="1347.20,1383.66 1345.33,1386.87 1342.17,1389.04 1337.71,1390.17 1331.97,1390.26"/>
    </edge>
    <edge id=":484_12" function="internal">
        <lane id=":484_12_0" index="0" speed="8.65" length="13.52" width="3.30" shape="1332.19,1386.96 1336.77,1386.95 1340.27,1386.22 1342.70,1384.78 1344.06,1382.63"/>
    </edge>
    <edge id=":484_13" function="internal">
        <lane id=":484_13_0" index="0" speed="13.00" length="23.08" width="3.30" shape="1332.19,1386.96 1337.09,1387.96 1343.29,1390.05 1349.29,1392.66 1353.59,1395.21"/>
    </edge>
    <edge id=":484_14" function="internal">
        <lane id=":484_14_0" index="0" speed="10.29" length="21.62" width="3.30" shape="1332.19,1386.96 1337.91,1388.15 1342.11,1390.83 1344.81,1395.02 1346.00,1400.71"/>
    </edge>
    <edge id=":484_15" function="internal">
        <lane id=":484_15_0" index="0" speed="7.49" length="19.23" width="3.30" shape="1332.19,1386.96 1338.17,1388.07 1340.86,1390.36 1340.26,1393.84 1336.36,1398.51"/>
    </edge>
    <edge id=":484_16" function="internal">
        <lane id=":484_16_0" index="0" speed="5.54" length="9.76" width="3.30" shape="1334.09,1396.12 1336.07,1393.75 1336.37,1391.98 1335.01,1390.82 1331.97,1390.26"/>
    </edge>
    <edge id=":484_17" function="internal">
        <lane id=":484_17_0" index="0" speed="13.00" length="16.91" width="3.30" shape="1334.09,1396.12 1336.96,1393.23 1339.85,1389.87 1342.35,1386.26 1344.06,1382.63"/>
    </edge>
    <edge id=":484_18" function="internal">
        <lane id=":484_18_0" index="0" speed="10.31" length="21.63" width="3.30" shape="1334.09,1396.12 1338.83,1392.72 1343.66,1391.43 1348.58,1392.27 1353.59,1395.21"/>
    </edge>
    <edge id=":484_19" function="internal">
        <lane id=":484_19_0" index="0" speed="7.58" length="19.25" width="3.30" shape="1334.09,1396.12 1338.92,1392.52 1342.52,1392.09 1344.88,1394.82 1346.00,1400.71"/>
    </edge>
    <edge id=":546_0" function="internal">
        <lane id=":546_0_0" index="0" speed="13.00" length="15.26" width="3.30" shape="1415.63,1136.96 1413.27,1139.80 1411.70,1143.25 1410.66,1147.02 1409.85,1150.79"/>
    </edge>
    <edge id=":546_1" function="internal">
        <lane id=":546_1_0" index="0" speed="13.00" length="17.04" width="3.30" shape="1415.63,1136.96 1412.42,1139.45 1408.77,1141.98 1405.02,1144.40 1401.57,1146.55"/>
    </edge>
    <edge id=":546_2" function="internal">
        <lane id=":546_2_0" index="0" speed="13.00" length="16.54" width="3.30" shape="1399.83,1143.74 1403.23,1141.64 1406.83,1139.32 1410.35,1136.89 1413.50,1134.44"/>
    </edge>
    <edge id=":546_3" function="internal">
        <lane id=":546_3_0" index="0" speed="7.49" length="19.42" width="3.30" shape="1399.83,1143.74 1405.42,1141.13 1408.95,1141.43 1410.43,1144.65 1409.85,1150.79"/>
    </edge>
    <edge id=":546_4" function="internal">
        <lane id=":546_4_0" index="0" speed="5.53" length="9.81" width="3.30" shape="1406.63,1150.11 1406.92,1147.01 1406.17,1145.39 1404.39,1145.23 1401.57,1146.55"/>
    </edge>
    <edge id=":546_5" function="internal">
        <lane id=":546_5_0" index="0" speed="13.00" length="17.35" width="3.30" shape="1406.63,1150.11 1407.60,1146.06 1409.02,1141.66 1410.96,1137.57 1413.50,1134.44"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="11.87" length="12.88" width="3.30" shape="1237.14,1031.39 1234.01,1032.54 1231.67,1034.36 1229.74,1036.76 1227.82,1039.68"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="13.00" length="15.16" width="3.30" shape="1237.14,1031.39 1233.42,1031.93 1229.62,1032.07 1225.81,1031.91 1222.04,1031.57"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="13.00" length="14.12" width="3.30" shape="1222.39,1028.29 1225.99,1028.64 1229.45,1028.82 1232.88,1028.70 1236.44,1028.16"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="7.51" length="16.80" width="3.30" shape="1222.39,1028.29 1227.23,1029.47 1229.75,1031.76 1229.95,1035.17 1227.82,1039.68"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="5.77" length="9.30" width="3.30" shape="1225.05,1037.88 1226.23,1035.38 1226.12,1033.50 1224.73,1032.23 1222.04,1031.57"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="12.92" length="15.32" width="3.30" shape="1225.05,1037.88 1227.29,1034.74 1229.94,1031.84 1232.98,1029.54 1236.44,1028.16"/>
    </edge>
    <edge id=":652_0" function="internal">
        <lane id=":652_0_0" index="0" speed="6.53" length="9.87" width="3.30" shape="709.05,506.87 707.37,504.96 705.41,504.20 703.17,504.59 700.65,506.12"/>
    </edge>
    <edge id=":652_1" function="internal">
        <lane id=":652_1_0" index="0" speed="13.00" length="15.32" width="3.30" shape="709.05,506.87 706.84,503.79 704.22,500.96 701.31,498.42 698.20,496.23"/>
    </edge>
    <edge id=":652_2" function="internal">
        <lane id=":652_2_0" index="0" speed="9.46" length="14.91" width="3.30" shape="709.05,506.87 707.32,503.18 706.81,499.63 707.51,496.23 709.43,492.98"/>
    </edge>
    <edge id=":652_3" function="internal">
        <lane id=":652_3_0" index="0" speed="8.14" length="10.84" width="3.30" shape="712.01,495.03 710.65,497.37 710.17,499.83 710.57,502.42 711.85,505.13"/>
    </edge>
    <edge id=":652_4" function="internal">
        <lane id=":652_4_0" index="0" speed="13.00" length="15.91" width="3.30" shape="712.01,495.03 709.47,497.98 706.63,500.88 703.64,503.63 700.65,506.12"/>
    </edge>
    <edge id=":652_5" function="internal">
        <lane id=":652_5_0" index="0" speed="8.68" length="15.43" width="3.30" shape="712.01,495.03 709.18,497.58 705.93,498.63 702.27,498.18 698.20,496.23"/>
    </edge>
    <edge id=":652_6" function="internal">
        <lane id=":652_6_0" index="0" speed="7.27" length="10.53" width="3.30" shape="699.96,493.44 702.82,494.85 705.36,495.24 707.56,494.62 709.43,492.98"/>
    </edge>
    <edge id=":652_7" function="internal">
        <lane id=":652_7_0" index="0" speed="13.00" length="16.79" width="3.30" shape="699.96,493.44 703.23,495.80 706.50,498.69 709.48,501.89 711.85,505.13"/>
    </edge>
    <edge id=":652_8" function="internal">
        <lane id=":652_8_0" index="0" speed="7.61" length="15.97" width="3.30" shape="699.96,493.44 703.48,496.43 704.77,499.54 703.83,502.77 700.65,506.12"/>
    </edge>
    <edge id=":652_9" function="internal">
        <lane id=":652_9_0" index="0" speed="5.94" length="9.21" width="3.30" shape="698.60,503.54 700.43,501.61 700.97,499.75 700.23,497.95 698.20,496.23"/>
    </edge>
    <edge id=":652_10" function="internal">
        <lane id=":652_10_0" index="0" speed="13.00" length="15.16" width="3.30" shape="698.60,503.54 701.50,501.13 704.31,498.56 706.97,495.84 709.43,492.98"/>
    </edge>
    <edge id=":652_11" function="internal">
        <lane id=":652_11_0" index="0" speed="8.06" length="15.66" width="3.30" shape="698.60,503.54 702.51,501.19 706.02,500.67 709.13,501.99 711.85,505.13"/>
    </edge>
    <edge id=":654_0" function="internal">
        <lane id=":654_0_0" index="0" speed="6.04" length="9.18" width="3.30" shape="880.62,551.03 878.23,549.94 876.27,550.01 874.73,551.23 873.61,553.60"/>
    </edge>
    <edge id=":654_1" function="internal">
        <lane id=":654_1_0" index="0" speed="13.00" length="18.29" width="3.30" shape="880.62,551.03 877.29,548.39 873.90,544.88 870.87,541.04 868.61,537.42"/>
    </edge>
    <edge id=":654_2" function="internal">
        <lane id=":654_2_0" index="0" speed="8.66" length="17.07" width="3.30" shape="880.62,551.03 877.32,548.08 875.85,544.63 876.23,540.70 878.45,536.29"/>
    </edge>
    <edge id=":654_3" function="internal">
        <lane id=":654_3_0" index="0" speed="7.26" length="11.66" width="3.30" shape="881.19,538.13 879.62,541.21 879.29,543.92 880.22,546.27 882.40,548.26"/>
    </edge>
    <edge id=":654_4" function="internal">
        <lane id=":654_4_0" index="0" speed="13.00" length="17.27" width="3.30" shape="881.19,538.13 879.03,541.63 876.90,545.63 875.02,549.75 873.61,553.60"/>
    </edge>
    <edge id=":654_5" function="internal">
        <lane id=":654_5_0" index="0" speed="7.50" length="16.97" width="3.30" shape="881.19,538.13 877.82,541.92 874.60,543.06 871.53,541.56 868.61,537.42"/>
    </edge>
    <edge id=":654_6" function="internal">
        <lane id=":654_6_0" index="0" speed="5.74" length="9.33" width="3.30" shape="871.54,535.89 873.14,538.17 874.83,539.00 876.60,538.37 878.45,536.29"/>
    </edge>
    <edge id=":654_7" function="internal">
        <lane id=":654_7_0" index="0" speed="13.00" length="16.60" width="3.30" shape="871.54,535.89 873.62,539.32 876.26,542.73 879.25,545.81 882.40,548.26"/>
    </edge>
    <edge id=":654_8" function="internal">
        <lane id=":654_8_0" index="0" speed="13.00" length="18.13" width="3.30" shape="871.54,535.89 873.04,539.86 873.99,544.62 874.23,549.44 873.61,553.60"/>
    </edge>
    <edge id=":654_9" function="internal">
        <lane id=":654_9_0" index="0" speed="13.00" length="15.66" width="3.30" shape="870.46,552.63 871.11,548.86 870.95,544.90 870.08,540.99 868.61,537.42"/>
    </edge>
    <edge id=":654_10" function="internal">
        <lane id=":654_10_0" index="0" speed="13.00" length="18.24" width="3.30" shape="870.46,552.63 871.93,548.65 873.96,544.22 876.23,539.92 878.45,536.29"/>
    </edge>
    <edge id=":654_11" function="internal">
        <lane id=":654_11_0" index="0" speed="7.68" length="15.65" width="3.30" shape="870.46,552.63 872.36,548.58 874.99,546.51 878.33,546.40 882.40,548.26"/>
    </edge>
    <edge id=":666_0" function="internal">
        <lane id=":666_0_0" index="0" speed="13.00" length="19.71" width="3.30" shape="646.82,943.28 643.76,946.57 639.94,950.33 635.97,953.95 632.50,956.79"/>
    </edge>
    <edge id=":666_1" function="internal">
        <lane id=":666_1_0" index="0" speed="10.28" length="21.20" width="3.30" shape="646.82,943.28 642.67,946.81 638.11,948.33 633.13,947.83 627.74,945.33"/>
    </edge>
    <edge id=":666_2" function="internal">
        <lane id=":666_2_0" index="0" speed="7.61" length="18.96" width="3.30" shape="646.82,943.28 642.63,946.95 639.19,947.46 636.49,944.81 634.53,939.00"/>
    </edge>
    <edge id=":666_3" function="internal">
        <lane id=":666_3_0" index="0" speed="5.80" length="10.35" width="3.30" shape="637.76,938.31 638.84,941.61 640.29,943.17 642.12,943.01 644.33,941.12"/>
    </edge>
    <edge id=":666_4" function="internal">
        <lane id=":666_4_0" index="0" speed="11.46" length="20.36" width="3.30" shape="637.76,938.31 638.44,944.18 637.79,949.22 635.81,953.42 632.50,956.79"/>
    </edge>
    <edge id=":666_5" function="internal">
        <lane id=":666_5_0" index="0" speed="7.50" length="19.56" width="3.30" shape="637.76,938.31 638.37,944.51 636.90,947.75 633.36,948.02 627.74,945.33"/>
    </edge>
    <edge id=":666_6" function="internal">
        <lane id=":666_6_0" index="0" speed="5.53" length="9.84" width="3.30" shape="629.49,942.54 632.32,943.89 634.10,943.75 634.84,942.12 634.53,939.00"/>
    </edge>
    <edge id=":666_7" function="internal">
        <lane id=":666_7_0" index="0" speed="9.12" length="16.46" width="3.30" shape="629.49,942.54 633.72,944.52 637.61,944.94 641.14,943.81 644.33,941.12"/>
    </edge>
    <edge id=":666_8" function="internal">
        <lane id=":666_8_0" index="0" speed="8.04" length="18.40" width="3.30" shape="629.49,942.54 634.20,946.26 636.27,949.87 635.70,953.38 632.50,956.79"/>
    </edge>
    <edge id=":666_9" function="internal">
        <lane id=":666_9_0" index="0" speed="6.49" length="11.49" width="3.30" shape="630.54,954.14 632.29,952.15 632.42,950.02 630.90,947.75 627.74,945.33"/>
    </edge>
    <edge id=":666_10" function="internal">
        <lane id=":666_10_0" index="0" speed="10.38" length="16.57" width="3.30" shape="630.54,954.14 633.13,951.45 634.66,948.04 635.13,943.89 634.53,939.00"/>
    </edge>
    <edge id=":666_11" function="internal">
        <lane id=":666_11_0" index="0" speed="13.00" length="18.99" width="3.30" shape="630.54,954.14 633.92,951.38 637.71,947.93 641.36,944.33 644.33,941.12"/>
    </edge>
    <edge id=":670_0" function="internal">
        <lane id=":670_0_0" index="0" speed="8.54" length="10.43" width="3.30" shape="452.03,1098.00 449.84,1095.91 447.59,1094.59 445.26,1094.05 442.86,1094.28"/>
    </edge>
    <edge id=":670_1" function="internal">
        <lane id=":670_1_0" index="0" speed="7.94" length="14.76" width="3.30" shape="452.03,1098.00 449.81,1094.56 449.30,1091.31 450.50,1088.25 453.40,1085.37"/>
    </edge>
    <edge id=":670_2" function="internal">
        <lane id=":670_2_0" index="0" speed="6.38" length="9.12" width="3.30" shape="455.37,1088.02 453.57,1089.80 452.83,1091.69 453.15,1093.70 454.52,1095.83"/>
    </edge>
    <edge id=":670_3" function="internal">
        <lane id=":670_3_0" index="0" speed="13.00" length="14.08" width="3.30" shape="455.37,1088.02 452.40,1090.08 449.43,1091.81 446.30,1093.20 442.86,1094.28"/>
    </edge>
    <edge id=":670_4" function="internal">
        <lane id=":670_4_0" index="0" speed="13.00" length="12.80" width="3.30" shape="442.06,1091.08 445.31,1090.09 448.04,1088.88 450.62,1087.34 453.40,1085.37"/>
    </edge>
    <edge id=":670_5" function="internal">
        <lane id=":670_5_0" index="0" speed="9.84" length="14.08" width="3.30" shape="442.06,1091.08 445.39,1090.73 448.58,1091.40 451.63,1093.10 454.52,1095.83"/>
    </edge>
    <edge id=":691_0" function="internal">
        <lane id=":691_0_0" index="0" speed="10.59" length="13.23" width="3.30" shape="505.42,868.71 502.49,867.32 499.40,866.73 496.14,866.94 492.71,867.93"/>
    </edge>
    <edge id=":691_1" function="internal">
        <lane id=":691_1_0" index="0" speed="13.00" length="16.34" width="3.30" shape="505.42,868.71 502.19,866.42 499.00,863.68 496.02,860.70 493.45,857.69"/>
    </edge>
    <edge id=":691_2" function="internal">
        <lane id=":691_2_0" index="0" speed="8.11" length="15.39" width="3.30" shape="505.42,868.71 502.34,866.03 500.99,862.95 501.39,859.47 503.52,855.58"/>
    </edge>
    <edge id=":691_3" function="internal">
        <lane id=":691_3_0" index="0" speed="6.59" length="9.78" width="3.30" shape="506.18,857.53 504.78,860.05 504.48,862.28 505.28,864.24 507.17,865.91"/>
    </edge>
    <edge id=":691_4" function="internal">
        <lane id=":691_4_0" index="0" speed="13.00" length="17.19" width="3.30" shape="506.18,857.53 503.48,860.59 500.08,863.55 496.36,866.10 492.71,867.93"/>
    </edge>
    <edge id=":691_5" function="internal">
        <lane id=":691_5_0" index="0" speed="7.30" length="14.05" width="3.30" shape="506.18,857.53 503.50,859.47 499.85,860.15 496.18,859.56 493.45,857.69"/>
    </edge>
    <edge id=":691_6" function="internal">
        <lane id=":691_6_0" index="0" speed="6.03" length="9.19" width="3.30" shape="496.05,855.66 497.95,857.49 499.82,858.09 501.68,857.45 503.52,855.58"/>
    </edge>
    <edge id=":691_7" function="internal">
        <lane id=":691_7_0" index="0" speed="13.00" length="15.19" width="3.30" shape="496.05,855.66 498.49,858.56 501.17,861.27 504.08,863.75 507.17,865.91"/>
    </edge>
    <edge id=":691_8" function="internal">
        <lane id=":691_8_0" index="0" speed="7.67" length="15.69" width="3.30" shape="496.05,855.66 498.28,859.57 498.46,862.91 496.61,865.70 492.71,867.93"/>
    </edge>
    <edge id=":691_9" function="internal">
        <lane id=":691_9_0" index="0" speed="6.02" length="9.18" width="3.30" shape="491.49,864.87 493.77,863.56 494.86,861.93 494.75,859.97 493.45,857.69"/>
    </edge>
    <edge id=":691_10" function="internal">
        <lane id=":691_10_0" index="0" speed="13.00" length="15.38" width="3.30" shape="491.49,864.87 494.91,863.20 498.14,861.04 501.05,858.47 503.52,855.58"/>
    </edge>
    <edge id=":691_11" function="internal">
        <lane id=":691_11_0" index="0" speed="11.64" length="16.09" width="3.30" shape="491.49,864.87 495.25,864.00 499.61,863.92 503.83,864.57 507.17,865.91"/>
    </edge>
    <edge id=":761_0" function="internal">
        <lane id=":761_0_0" index="0" speed="5.55" length="9.72" width="3.30" shape="593.60,748.04 592.61,745.14 591.26,743.96 589.54,744.48 587.45,746.72"/>
    </edge>
    <edge id=":761_1" function="internal">
        <lane id=":761_1_0" index="0" speed="13.00" length="16.85" width="3.30" shape="593.60,748.04 592.69,744.09 591.53,739.85 590.10,735.71 588.41,732.06"/>
    </edge>
    <edge id=":761_2" function="internal">
        <lane id=":761_2_0" index="0" speed="13.00" length="17.83" width="3.30" shape="591.30,730.45 593.04,734.24 594.58,738.70 595.86,743.26 596.83,747.35"/>
    </edge>
    <edge id=":761_3" function="internal">
        <lane id=":761_3_0" index="0" speed="10.71" length="17.61" width="3.30" shape="591.30,730.45 592.37,733.82 592.08,737.65 590.45,741.95 587.45,746.72"/>
    </edge>
    <edge id=":761_4" function="internal">
        <lane id=":761_4_0" index="0" speed="9.55" length="13.86" width="3.30" shape="584.79,744.77 587.30,740.87 588.74,737.44 589.11,734.51 588.41,732.06"/>
    </edge>
    <edge id=":761_5" function="internal">
        <lane id=":761_5_0" index="0" speed="7.48" length="19.03" width="3.30" shape="584.79,744.77 588.88,740.39 592.24,739.36 594.89,741.68 596.83,747.35"/>
    </edge>
    <edge id=":785_0" function="internal">
        <lane id=":785_0_0" index="0" speed="13.00" length="15.23" width="3.30" shape="537.99,641.68 536.19,638.34 534.47,634.93 532.83,631.47 531.27,628.02"/>
    </edge>
    <edge id=":785_1" function="internal">
        <lane id=":785_1_0" index="0" speed="8.77" length="15.07" width="3.30" shape="537.99,641.68 536.71,638.17 536.89,634.80 538.50,631.57 541.57,628.49"/>
    </edge>
    <edge id=":785_2" function="internal">
        <lane id=":785_2_0" index="0" speed="7.37" length="10.36" width="3.30" shape="543.62,631.07 541.43,633.24 540.24,635.46 540.06,637.74 540.87,640.07"/>
    </edge>
    <edge id=":785_3" function="internal">
        <lane id=":785_3_0" index="0" speed="7.69" length="15.57" width="3.30" shape="543.62,631.07 539.79,633.31 536.46,633.55 533.62,631.79 531.27,628.02"/>
    </edge>
    <edge id=":785_4" function="internal">
        <lane id=":785_4_0" index="0" speed="6.06" length="9.17" width="3.30" shape="534.29,626.69 535.67,628.91 537.35,629.95 539.31,629.81 541.57,628.49"/>
    </edge>
    <edge id=":785_5" function="internal">
        <lane id=":785_5_0" index="0" speed="13.00" length="14.92" width="3.30" shape="534.29,626.69 535.83,630.10 537.42,633.46 539.10,636.78 540.87,640.07"/>
    </edge>
    <edge id=":798_0" function="internal">
        <lane id=":798_0_0" index="0" speed="9.00" length="12.11" width="3.30" shape="1212.29,720.35 1211.57,717.98 1209.92,715.89 1207.34,714.08 1203.84,712.55"/>
    </edge>
    <edge id=":798_1" function="internal">
        <lane id=":798_1_0" index="0" speed="13.00" length="15.48" width="3.30" shape="1212.29,720.35 1210.29,705.00"/>
    </edge>
    <edge id=":798_2" function="internal">
        <lane id=":798_2_0" index="0" speed="13.00" length="15.63" width="3.30" shape="1213.56,704.51 1215.57,720.01"/>
    </edge>
    <edge id=":798_3" function="internal">
        <lane id=":798_3_0" index="0" speed="7.50" length="16.87" width="3.30" shape="1213.56,704.51 1213.62,709.54 1212.02,712.55 1208.76,713.56 1203.84,712.55"/>
    </edge>
    <edge id=":798_4" function="internal">
        <lane id=":798_4_0" index="0" speed="5.76" length="9.31" width="3.30" shape="1204.93,709.43 1207.64,709.99 1209.44,709.44 1210.33,707.77 1210.29,705.00"/>
    </edge>
    <edge id=":798_5" function="internal">
        <lane id=":798_5_0" index="0" speed="10.23" length="15.85" width="3.30" shape="1204.93,709.43 1209.31,711.40 1212.55,713.81 1214.63,716.68 1215.57,720.01"/>
    </edge>
    <edge id=":816_0" function="internal">
        <lane id=":816_0_0" index="0" speed="13.00" length="16.03" width="3.30" shape="1054.97,660.53 1051.31,659.15 1047.54,657.52 1043.86,655.70 1040.49,653.73"/>
    </edge>
    <edge id=":816_1" function="internal">
        <lane id=":816_1_0" index="0" speed="7.58" length="16.21" width="3.30" shape="1054.97,660.53 1050.77,658.37 1048.83,655.60 1049.14,652.24 1051.71,648.27"/>
    </edge>
    <edge id=":816_2" function="internal">
        <lane id=":816_2_0" index="0" speed="5.89" length="9.23" width="3.30" shape="1054.20,650.43 1052.74,652.69 1052.56,654.61 1053.67,656.18 1056.06,657.41"/>
    </edge>
    <edge id=":816_3" function="internal">
        <lane id=":816_3_0" index="0" speed="8.83" length="15.58" width="3.30" shape="1054.20,650.43 1050.82,653.56 1047.40,655.15 1043.96,655.20 1040.49,653.73"/>
    </edge>
    <edge id=":816_4" function="internal">
        <lane id=":816_4_0" index="0" speed="7.45" length="10.81" width="3.30" shape="1042.27,650.95 1044.57,651.89 1046.91,651.75 1049.29,650.55 1051.71,648.27"/>
    </edge>
    <edge id=":816_5" function="internal">
        <lane id=":816_5_0" index="0" speed="13.00" length="15.26" width="3.30" shape="1042.27,650.95 1045.54,652.87 1048.97,654.58 1052.51,656.09 1056.06,657.41"/>
    </edge>
    <edge id=":818_0" function="internal">
        <lane id=":818_0_0" index="0" speed="5.56" length="9.68" width="3.30" shape="1181.73,512.02 1180.93,509.09 1179.65,507.82 1177.89,508.21 1175.64,510.25"/>
    </edge>
    <edge id=":818_1" function="internal">
        <lane id=":818_1_0" index="0" speed="13.00" length="16.50" width="3.30" shape="1181.73,512.02 1180.71,507.23 1179.18,503.22 1177.14,500.01 1174.59,497.60"/>
    </edge>
    <edge id=":818_2" function="internal">
        <lane id=":818_2_0" index="0" speed="13.00" length="19.13" width="3.30" shape="1176.52,494.92 1179.58,497.78 1182.00,501.51 1183.81,506.09 1184.99,511.54"/>
    </edge>
    <edge id=":818_3" function="internal">
        <lane id=":818_3_0" index="0" speed="8.62" length="17.72" width="3.30" shape="1176.52,494.92 1179.33,497.94 1180.12,501.51 1178.89,505.61 1175.64,510.25"/>
    </edge>
    <edge id=":818_4" function="internal">
        <lane id=":818_4_0" index="0" speed="7.22" length="12.09" width="3.30" shape="1173.15,508.09 1175.54,504.77 1176.58,501.92 1176.26,499.53 1174.59,497.60"/>
    </edge>
    <edge id=":818_5" function="internal">
        <lane id=":818_5_0" index="0" speed="7.47" length="18.84" width="3.30" shape="1173.15,508.09 1177.52,504.11 1180.95,503.36 1183.44,505.84 1184.99,511.54"/>
    </edge>
    <edge id=":832_0" function="internal">
        <lane id=":832_0_0" index="0" speed="7.41" length="12.30" width="3.30" shape="1000.28,371.68 997.92,370.71 995.48,371.14 992.96,372.97 990.35,376.21"/>
    </edge>
    <edge id=":832_1" function="internal">
        <lane id=":832_1_0" index="0" speed="13.00" length="16.49" width="3.30" shape="1000.28,371.68 996.77,369.94 992.64,369.00 988.34,368.72 984.32,368.95"/>
    </edge>
    <edge id=":832_2" function="internal">
        <lane id=":832_2_0" index="0" speed="13.00" length="18.85" width="3.30" shape="983.93,365.68 988.31,365.54 993.41,366.02 998.34,367.17 1002.21,369.00"/>
    </edge>
    <edge id=":832_3" function="internal">
        <lane id=":832_3_0" index="0" speed="7.47" length="18.84" width="3.30" shape="983.93,365.68 989.84,365.68 992.88,367.44 993.05,370.95 990.35,376.21"/>
    </edge>
    <edge id=":832_4" function="internal">
        <lane id=":832_4_0" index="0" speed="5.56" length="9.68" width="3.30" shape="987.61,374.36 989.00,371.66 988.91,369.86 987.35,368.96 984.32,368.95"/>
    </edge>
    <edge id=":832_5" function="internal">
        <lane id=":832_5_0" index="0" speed="8.78" length="17.70" width="3.30" shape="987.61,374.36 991.23,370.02 994.87,367.68 998.53,367.34 1002.21,369.00"/>
    </edge>
    <edge id=":955_0" function="internal">
        <lane id=":955_0_0" index="0" speed="5.83" length="9.26" width="3.30" shape="796.43,398.59 794.85,396.37 793.15,395.51 791.31,396.02 789.34,397.90"/>
    </edge>
    <edge id=":955_1" function="internal">
        <lane id=":955_1_0" index="0" speed="7.64" length="16.34" width="3.30" shape="796.43,398.59 794.81,394.05 795.23,390.63 797.71,388.31 802.23,387.10"/>
    </edge>
    <edge id=":955_2" function="internal">
        <lane id=":955_2_0" index="0" speed="5.97" length="9.44" width="3.30" shape="802.61,390.38 800.03,391.08 798.63,392.42 798.40,394.42 799.36,397.06"/>
    </edge>
    <edge id=":955_3" function="internal">
        <lane id=":955_3_0" index="0" speed="13.00" length="15.60" width="3.30" shape="802.61,390.38 798.88,391.25 795.28,392.89 792.03,395.16 789.34,397.90"/>
    </edge>
    <edge id=":955_4" function="internal">
        <lane id=":955_4_0" index="0" speed="13.00" length="18.08" width="3.30" shape="786.76,395.84 789.79,392.91 793.80,390.23 798.15,388.16 802.23,387.10"/>
    </edge>
    <edge id=":955_5" function="internal">
        <lane id=":955_5_0" index="0" speed="7.54" length="16.45" width="3.30" shape="786.76,395.84 790.26,392.51 793.53,391.60 796.56,393.12 799.36,397.06"/>
    </edge>

    <edge id="-1090" from="1089" to="652" priority="-1">
        <lane id="-1090_0" index="0" speed="13.00" length="150.97" width="3.30" shape="572.31,412.83 699.96,493.44"/>
    </edge>
    <edge id="-1094" from="1093" to="670" priority="-1">
        <lane id="-1094_0" index="0" speed="13.00" length="153.04" width="3.30" shape="293.67,1128.50 442.06,1091.08"/>
    </edge>
    <edge id="-1105" from="1104" to="1089" priority="-1">
        <lane id="-1105_0" index="0" speed="13.00" length="122.76" width="3.30" shape="455.58,340.31 559.88,405.05"/>
    </edge>
    <edge id="-1110" from="1109" to="1093" priority="-1">
        <lane id="-1110_0" index="0" speed="13.00" length="234.42" width="3.30" shape="55.57,1052.12 277.74,1126.92"/>
    </edge>
    <edge id="-1116" from="1115" to="1093" priority="-1">
        <lane id="-1116_0" index="0" speed="13.00" length="153.49" width="3.30" shape="239.03,975.05 285.57,1121.32"/>
    </edge>
    <edge id="-1123" from="1122" to="472" priority="-1">
        <lane id="-1123_0" index="0" speed="13.00" length="196.24" width="3.30" shape="1663.38,1549.06 1501.92,1437.51"/>
    </edge>
    <edge id="-1131" from="1130" to="484" priority="-1">
        <lane id="-1131_0" index="0" speed="13.00" length="141.17" width="3.30" shape="1352.25,1541.78 1342.71,1400.93"/>
    </edge>
    <edge id="-1151" from="1150" to="484" priority="-1">
        <lane id="-1151_0" index="0" speed="13.00" length="190.25" width="3.30" shape="1196.15,1527.15 1334.09,1396.12"/>
    </edge>
    <edge id="-120" from="119" to="6" priority="-1">
        <lane id="-120_0" index="0" speed="13.00" length="206.01" width="3.30" shape="1017.49,1006.85 1222.39,1028.29"/>
    </edge>
    <edge id="-1217" from="1216" to="484" priority="-1">
        <lane id="-1217_0" index="0" speed="13.00" length="123.31" width="3.30" shape="1448.13,1474.44 1351.54,1397.80"/>
    </edge>
    <edge id="-1221" from="1220" to="1104" priority="-1">
        <lane id="-1221_0" index="0" speed="13.00" length="164.18" width="3.30" shape="480.80,507.73 445.59,347.37"/>
    </edge>
    <edge id="-1223" from="1222" to="1104" priority="-1">
        <lane id="-1223_0" index="0" speed="13.00" length="211.65" width="3.30" shape="633.81,221.16 453.49,331.99"/>
    </edge>
    <edge id="-1225" from="1224" to="1104" priority="-1">
        <lane id="-1225_0" index="0" speed="13.00" length="214.64" width="3.30" shape="223.46,345.81 437.79,334.20"/>
    </edge>
    <edge id="-1228" from="1220" to="785" priority="-1">
        <lane id="-1228_0" index="0" speed="13.00" length="113.18" width="3.30" shape="488.71,523.09 534.29,626.69"/>
    </edge>
    <edge id="-1237" from="1150" to="1130" priority="-1">
        <lane id="-1237_0" index="0" speed="13.00" length="147.07" width="3.30" shape="1200.48,1535.51 1346.89,1549.46"/>
    </edge>
    <edge id="-1238" from="1216" to="1130" priority="-1">
        <lane id="-1238_0" index="0" speed="13.00" length="109.56" width="3.30" shape="1450.15,1479.64 1363.65,1546.89"/>
    </edge>
    <edge id="-1248" from="1247" to="1130" priority="-1">
        <lane id="-1248_0" index="0" speed="13.00" length="134.61" width="3.30" shape="1393.87,1687.15 1354.82,1558.33"/>
    </edge>
    <edge id="-1249" from="223" to="1150" priority="-1">
        <lane id="-1249_0" index="0" speed="13.00" length="147.19" width="3.30" shape="1150.82,1384.07 1188.29,1526.41"/>
    </edge>
    <edge id="-1253" from="1252" to="1150" priority="-1">
        <lane id="-1253_0" index="0" speed="13.00" length="227.16" width="3.30" shape="954.54,1552.02 1181.07,1535.04"/>
    </edge>
    <edge id="-126" from="125" to="119" priority="-1">
        <lane id="-126_0" index="0" speed="13.00" length="110.66" width="3.30" shape="889.72,1021.85 999.47,1007.65"/>
    </edge>
    <edge id="-1264" from="1263" to="546" priority="-1">
        <lane id="-1264_0" index="0" speed="13.00" length="194.72" width="3.30" shape="1564.17,1011.06 1415.63,1136.96"/>
    </edge>
    <edge id="-1267" from="1089" to="1220" priority="-1">
        <lane id="-1267_0" index="0" speed="13.00" length="115.87" width="3.30" shape="562.24,417.54 492.85,510.34"/>
    </edge>
    <edge id="-1271" from="1270" to="1222" priority="-1">
        <lane id="-1271_0" index="0" speed="13.00" length="214.84" width="3.30" shape="860.78,257.86 649.75,217.59"/>
    </edge>
    <edge id="-1277" from="1276" to="1222" priority="-1">
        <lane id="-1277_0" index="0" speed="13.00" length="218.18" width="3.30" shape="433.64,120.02 632.98,208.70"/>
    </edge>
    <edge id="-1279" from="1278" to="1222" priority="-1">
        <lane id="-1279_0" index="0" speed="13.00" length="235.36" width="3.30" shape="759.40,0.79 647.20,207.68"/>
    </edge>
    <edge id="-128" from="127" to="119" priority="-1">
        <lane id="-128_0" index="0" speed="13.00" length="124.88" width="3.30" shape="984.47,878.01 1010.97,1000.05"/>
    </edge>
    <edge id="-1281" from="1280" to="1224" priority="-1">
        <lane id="-1281_0" index="0" speed="13.00" length="237.97" width="3.30" shape="356.94,550.33 218.05,357.10"/>
    </edge>
    <edge id="-1285" from="1284" to="1224" priority="-1">
        <lane id="-1285_0" index="0" speed="13.00" length="161.41" width="3.30" shape="210.15,176.95 214.90,338.29"/>
    </edge>
    <edge id="-1291" from="1290" to="1224" priority="-1">
        <lane id="-1291_0" index="0" speed="13.00" length="231.84" width="3.30" shape="0.77,233.71 205.76,342.02"/>
    </edge>
    <edge id="-1297" from="1296" to="1224" priority="-1">
        <lane id="-1297_0" index="0" speed="13.00" length="219.66" width="3.30" shape="88.96,539.58 207.37,354.57"/>
    </edge>
    <edge id="-13" from="12" to="1" priority="-1">
        <lane id="-13_0" index="0" speed="13.00" length="157.43" width="3.30" shape="1317.39,1196.14 1170.06,1140.66"/>
    </edge>
    <edge id="-1317" from="1316" to="691" priority="-1">
        <lane id="-1317_0" index="0" speed="13.00" length="137.81" width="3.30" shape="411.54,746.81 496.05,855.66"/>
    </edge>
    <edge id="-1335" from="1334" to="691" priority="-1">
        <lane id="-1335_0" index="0" speed="13.00" length="101.68" width="3.30" shape="396.99,902.39 491.49,864.87"/>
    </edge>
    <edge id="-1337" from="1334" to="1115" priority="-1">
        <lane id="-1337_0" index="0" speed="13.00" length="171.85" width="3.30" shape="398.00,905.54 239.95,973.04"/>
    </edge>
    <edge id="-1347" from="1346" to="1252" priority="-1">
        <lane id="-1347_0" index="0" speed="13.00" length="131.36" width="3.30" shape="1004.35,1426.51 950.56,1546.35"/>
    </edge>
    <edge id="-1351" from="1350" to="1252" priority="-1">
        <lane id="-1351_0" index="0" speed="13.00" length="196.45" width="3.30" shape="744.71,1522.45 938.96,1551.78"/>
    </edge>
    <edge id="-1354" from="1353" to="1263" priority="-1">
        <lane id="-1354_0" index="0" speed="13.00" length="117.09" width="3.30" shape="1695.58,1006.77 1578.50,1005.82"/>
    </edge>
    <edge id="-1362" from="1361" to="1263" priority="-1">
        <lane id="-1362_0" index="0" speed="13.00" length="223.53" width="3.30" shape="1644.16,1224.24 1571.16,1012.97"/>
    </edge>
    <edge id="-142" from="141" to="119" priority="-1">
        <lane id="-142_0" index="0" speed="13.00" length="158.16" width="3.30" shape="913.66,1146.68 1003.17,1016.28"/>
    </edge>
    <edge id="-149" from="148" to="127" priority="-1">
        <lane id="-149_0" index="0" speed="13.00" length="232.55" width="3.30" shape="1218.92,837.20 988.83,870.99"/>
    </edge>
    <edge id="-153" from="152" to="127" priority="-1">
        <lane id="-153_0" index="0" speed="13.00" length="215.08" width="3.30" shape="835.07,701.27 976.82,863.02"/>
    </edge>
    <edge id="-159" from="158" to="127" priority="-1">
        <lane id="-159_0" index="0" speed="13.00" length="114.00" width="3.30" shape="869.08,919.79 972.78,872.45"/>
    </edge>
    <edge id="-160" from="158" to="141" priority="-1">
        <lane id="-160_0" index="0" speed="13.00" length="215.10" width="3.30" shape="867.38,934.12 907.67,1145.42"/>
    </edge>
    <edge id="-164" from="163" to="141" priority="-1">
        <lane id="-164_0" index="0" speed="13.00" length="161.23" width="3.30" shape="805.81,1295.08 900.84,1164.83"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" speed="13.00" length="115.80" width="3.30" shape="1117.94,1018.41 1160.76,1126.00"/>
    </edge>
    <edge id="-170" from="169" to="141" priority="-1">
        <lane id="-170_0" index="0" speed="13.00" length="190.11" width="3.30" shape="717.84,1097.73 899.71,1153.10"/>
    </edge>
    <edge id="-200" from="199" to="141" priority="-1">
        <lane id="-200_0" index="0" speed="13.00" length="120.10" width="3.30" shape="948.70,1281.48 910.05,1167.77"/>
    </edge>
    <edge id="-202" from="201" to="6" priority="-1">
        <lane id="-202_0" index="0" speed="13.00" length="119.21" width="3.30" shape="1353.65,1006.17 1237.14,1031.39"/>
    </edge>
    <edge id="-209" from="208" to="2" priority="-1">
        <lane id="-209_0" index="0" speed="13.00" length="223.69" width="3.30" shape="1375.26,1268.78 1153.31,1241.01"/>
    </edge>
    <edge id="-210" from="199" to="2" priority="-1">
        <lane id="-210_0" index="0" speed="13.00" length="184.06" width="3.30" shape="959.29,1285.25 1137.42,1238.89"/>
    </edge>
    <edge id="-224" from="223" to="2" priority="-1">
        <lane id="-224_0" index="0" speed="13.00" length="122.49" width="3.30" shape="1145.32,1369.13 1144.22,1246.65"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="13.00" length="88.15" width="3.30" shape="1145.41,1230.79 1160.10,1143.87"/>
    </edge>
    <edge id="-327" from="201" to="148" priority="-1">
        <lane id="-327_0" index="0" speed="13.00" length="201.63" width="3.30" shape="1355.26,996.34 1227.91,840.02"/>
    </edge>
    <edge id="-330" from="169" to="158" priority="-1">
        <lane id="-330_0" index="0" speed="13.00" length="213.18" width="3.30" shape="711.60,1088.10 855.41,930.73"/>
    </edge>
    <edge id="-354" from="353" to="158" priority="-1">
        <lane id="-354_0" index="0" speed="13.00" length="138.13" width="3.30" shape="753.11,829.43 859.11,917.99"/>
    </edge>
    <edge id="-457" from="163" to="169" priority="-1">
        <lane id="-457_0" index="0" speed="13.00" length="207.01" width="3.30" shape="794.34,1295.88 709.69,1106.97"/>
    </edge>
    <edge id="-459" from="458" to="169" priority="-1">
        <lane id="-459_0" index="0" speed="13.00" length="175.21" width="3.30" shape="584.88,1234.56 699.34,1101.91"/>
    </edge>
    <edge id="-462" from="461" to="201" priority="-1">
        <lane id="-462_0" index="0" speed="13.00" length="196.58" width="3.30" shape="1564.59,1005.16 1368.02,1004.25"/>
    </edge>
    <edge id="-471" from="470" to="208" priority="-1">
        <lane id="-471_0" index="0" speed="13.00" length="192.56" width="3.30" shape="1586.34,1272.44 1393.79,1269.93"/>
    </edge>
    <edge id="-473" from="472" to="208" priority="-1">
        <lane id="-473_0" index="0" speed="13.00" length="179.72" width="3.30" shape="1490.47,1425.55 1388.11,1277.82"/>
    </edge>
    <edge id="-485" from="484" to="208" priority="-1">
        <lane id="-485_0" index="0" speed="13.00" length="110.42" width="3.30" shape="1344.06,1382.63 1378.52,1277.73"/>
    </edge>
    <edge id="-547" from="546" to="208" priority="-1">
        <lane id="-547_0" index="0" speed="13.00" length="112.26" width="3.30" shape="1409.85,1150.79 1386.68,1260.64"/>
    </edge>
    <edge id="-651" from="353" to="152" priority="-1">
        <lane id="-651_0" index="0" speed="13.00" length="138.39" width="3.30" shape="748.78,819.47 822.39,702.27"/>
    </edge>
    <edge id="-653" from="652" to="152" priority="-1">
        <lane id="-653_0" index="0" speed="13.00" length="212.30" width="3.30" shape="711.85,505.13 823.73,685.57"/>
    </edge>
    <edge id="-655" from="654" to="152" priority="-1">
        <lane id="-655_0" index="0" speed="13.00" length="138.18" width="3.30" shape="873.61,553.60 833.15,685.72"/>
    </edge>
    <edge id="-667" from="666" to="353" priority="-1">
        <lane id="-667_0" index="0" speed="13.00" length="146.71" width="3.30" shape="644.33,941.12 740.62,830.42"/>
    </edge>
    <edge id="-668" from="458" to="163" priority="-1">
        <lane id="-668_0" index="0" speed="13.00" length="208.74" width="3.30" shape="589.41,1243.51 790.17,1300.69"/>
    </edge>
    <edge id="-669" from="199" to="163" priority="-1">
        <lane id="-669_0" index="0" speed="13.00" length="133.81" width="3.30" shape="944.98,1291.15 811.96,1305.71"/>
    </edge>
    <edge id="-671" from="670" to="458" priority="-1">
        <lane id="-671_0" index="0" speed="13.00" length="185.37" width="3.30" shape="454.52,1095.83 576.26,1235.61"/>
    </edge>
    <edge id="-675" from="546" to="12" priority="-1">
        <lane id="-675_0" index="0" speed="13.00" length="93.76" width="3.30" shape="1401.57,1146.55 1321.73,1195.72"/>
    </edge>
    <edge id="-678" from="472" to="470" priority="-1">
        <lane id="-678_0" index="0" speed="13.00" length="172.32" width="3.30" shape="1500.27,1423.41 1587.74,1274.93"/>
    </edge>
    <edge id="-681" from="223" to="484" priority="-1">
        <lane id="-681_0" index="0" speed="13.00" length="176.87" width="3.30" shape="1155.72,1375.11 1332.19,1386.96"/>
    </edge>
    <edge id="-688" from="670" to="666" priority="-1">
        <lane id="-688_0" index="0" speed="13.00" length="220.45" width="3.30" shape="453.40,1085.37 630.54,954.14"/>
    </edge>
    <edge id="-692" from="691" to="666" priority="-1">
        <lane id="-692_0" index="0" speed="13.00" length="144.33" width="3.30" shape="507.17,865.91 629.49,942.54"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" speed="13.00" length="105.89" width="3.30" shape="1227.82,1039.68 1170.10,1128.46"/>
    </edge>
    <edge id="-762" from="761" to="666" priority="-1">
        <lane id="-762_0" index="0" speed="13.00" length="195.30" width="3.30" shape="596.83,747.35 637.76,938.31"/>
    </edge>
    <edge id="-777" from="761" to="691" priority="-1">
        <lane id="-777_0" index="0" speed="13.00" length="137.41" width="3.30" shape="587.45,746.72 506.18,857.53"/>
    </edge>
    <edge id="-786" from="785" to="761" priority="-1">
        <lane id="-786_0" index="0" speed="13.00" length="103.49" width="3.30" shape="540.87,640.07 591.30,730.45"/>
    </edge>
    <edge id="-799" from="798" to="148" priority="-1">
        <lane id="-799_0" index="0" speed="13.00" length="107.98" width="3.30" shape="1215.57,720.01 1226.52,827.44"/>
    </edge>
    <edge id="-803" from="652" to="785" priority="-1">
        <lane id="-803_0" index="0" speed="13.00" length="200.67" width="3.30" shape="700.65,506.12 543.62,631.07"/>
    </edge>
    <edge id="-817" from="816" to="798" priority="-1">
        <lane id="-817_0" index="0" speed="13.00" length="157.69" width="3.30" shape="1056.06,657.41 1204.93,709.43"/>
    </edge>
    <edge id="-819" from="818" to="798" priority="-1">
        <lane id="-819_0" index="0" speed="13.00" length="195.08" width="3.30" shape="1184.99,511.54 1213.56,704.51"/>
    </edge>
    <edge id="-821" from="816" to="654" priority="-1">
        <lane id="-821_0" index="0" speed="13.00" length="190.01" width="3.30" shape="1040.49,653.73 880.62,551.03"/>
    </edge>
    <edge id="-833" from="832" to="654" priority="-1">
        <lane id="-833_0" index="0" speed="13.00" length="195.28" width="3.30" shape="990.35,376.21 881.19,538.13"/>
    </edge>
    <edge id="-848" from="818" to="816" priority="-1">
        <lane id="-848_0" index="0" speed="13.00" length="185.47" width="3.30" shape="1175.64,510.25 1054.20,650.43"/>
    </edge>
    <edge id="-952" from="818" to="832" priority="-1">
        <lane id="-952_0" index="0" speed="13.00" length="215.03" width="3.30" shape="1174.59,497.60 1000.28,371.68"/>
    </edge>
    <edge id="-956" from="955" to="832" priority="-1">
        <lane id="-956_0" index="0" speed="13.00" length="182.96" width="3.30" shape="802.23,387.10 983.93,365.68"/>
    </edge>
    <edge id="-971" from="955" to="652" priority="-1">
        <lane id="-971_0" index="0" speed="13.00" length="124.15" width="3.30" shape="789.34,397.90 712.01,495.03"/>
    </edge>
    <edge id="-973" from="654" to="955" priority="-1">
        <lane id="-973_0" index="0" speed="13.00" length="156.47" width="3.30" shape="868.61,537.42 796.43,398.59"/>
    </edge>
    <edge id="1090" from="652" to="1089" priority="-1">
        <lane id="1090_0" index="0" speed="13.00" length="150.97" width="3.30" shape="698.20,496.23 570.55,415.62"/>
    </edge>
    <edge id="1094" from="670" to="1093" priority="-1">
        <lane id="1094_0" index="0" speed="13.00" length="153.04" width="3.30" shape="442.86,1094.28 294.47,1131.70"/>
    </edge>
    <edge id="1105" from="1089" to="1104" priority="-1">
        <lane id="1105_0" index="0" speed="13.00" length="122.76" width="3.30" shape="558.14,407.86 453.84,343.11"/>
    </edge>
    <edge id="1110" from="1093" to="1109" priority="-1">
        <lane id="1110_0" index="0" speed="13.00" length="234.42" width="3.30" shape="276.69,1130.05 54.52,1055.25"/>
    </edge>
    <edge id="1116" from="1093" to="1115" priority="-1">
        <lane id="1116_0" index="0" speed="13.00" length="153.49" width="3.30" shape="282.42,1122.32 235.88,976.05"/>
    </edge>
    <edge id="1123" from="472" to="1122" priority="-1">
        <lane id="1123_0" index="0" speed="13.00" length="196.24" width="3.30" shape="1503.80,1434.79 1665.26,1546.34"/>
    </edge>
    <edge id="1131" from="484" to="1130" priority="-1">
        <lane id="1131_0" index="0" speed="13.00" length="141.17" width="3.30" shape="1346.00,1400.71 1355.54,1541.56"/>
    </edge>
    <edge id="1151" from="484" to="1150" priority="-1">
        <lane id="1151_0" index="0" speed="13.00" length="190.25" width="3.30" shape="1336.36,1398.51 1198.42,1529.54"/>
    </edge>
    <edge id="120" from="6" to="119" priority="-1">
        <lane id="120_0" index="0" speed="13.00" length="206.01" width="3.30" shape="1222.04,1031.57 1017.15,1010.13"/>
    </edge>
    <edge id="1217" from="484" to="1216" priority="-1">
        <lane id="1217_0" index="0" speed="13.00" length="123.31" width="3.30" shape="1353.59,1395.21 1450.18,1471.86"/>
    </edge>
    <edge id="1221" from="1104" to="1220" priority="-1">
        <lane id="1221_0" index="0" speed="13.00" length="164.18" width="3.30" shape="448.82,346.66 484.02,507.03"/>
    </edge>
    <edge id="1223" from="1104" to="1222" priority="-1">
        <lane id="1223_0" index="0" speed="13.00" length="211.65" width="3.30" shape="451.77,329.18 632.08,218.35"/>
    </edge>
    <edge id="1225" from="1104" to="1224" priority="-1">
        <lane id="1225_0" index="0" speed="13.00" length="214.64" width="3.30" shape="437.97,337.49 223.64,349.10"/>
    </edge>
    <edge id="1228" from="785" to="1220" priority="-1">
        <lane id="1228_0" index="0" speed="13.00" length="113.18" width="3.30" shape="531.27,628.02 485.69,524.42"/>
    </edge>
    <edge id="1237" from="1130" to="1150" priority="-1">
        <lane id="1237_0" index="0" speed="13.00" length="147.07" width="3.30" shape="1346.57,1552.74 1200.17,1538.80"/>
    </edge>
    <edge id="1238" from="1130" to="1216" priority="-1">
        <lane id="1238_0" index="0" speed="13.00" length="109.56" width="3.30" shape="1361.62,1544.28 1448.12,1477.04"/>
    </edge>
    <edge id="1248" from="1130" to="1247" priority="-1">
        <lane id="1248_0" index="0" speed="13.00" length="134.61" width="3.30" shape="1357.98,1557.37 1397.02,1686.19"/>
    </edge>
    <edge id="1249" from="1150" to="223" priority="-1">
        <lane id="1249_0" index="0" speed="13.00" length="147.19" width="3.30" shape="1185.10,1527.25 1147.63,1384.91"/>
    </edge>
    <edge id="1253" from="1150" to="1252" priority="-1">
        <lane id="1253_0" index="0" speed="13.00" length="227.16" width="3.30" shape="1181.31,1538.33 954.79,1555.31"/>
    </edge>
    <edge id="126" from="119" to="125" priority="-1">
        <lane id="126_0" index="0" speed="13.00" length="110.66" width="3.30" shape="999.89,1010.92 890.15,1025.12"/>
    </edge>
    <edge id="1264" from="546" to="1263" priority="-1">
        <lane id="1264_0" index="0" speed="13.00" length="194.72" width="3.30" shape="1413.50,1134.44 1562.04,1008.54"/>
    </edge>
    <edge id="1267" from="1220" to="1089" priority="-1">
        <lane id="1267_0" index="0" speed="13.00" length="115.87" width="3.30" shape="490.21,508.36 559.59,415.56"/>
    </edge>
    <edge id="1271" from="1222" to="1270" priority="-1">
        <lane id="1271_0" index="0" speed="13.00" length="214.84" width="3.30" shape="650.36,214.35 861.40,254.62"/>
    </edge>
    <edge id="1277" from="1222" to="1276" priority="-1">
        <lane id="1277_0" index="0" speed="13.00" length="218.18" width="3.30" shape="631.64,211.71 432.30,123.03"/>
    </edge>
    <edge id="1279" from="1222" to="1278" priority="-1">
        <lane id="1279_0" index="0" speed="13.00" length="235.36" width="3.30" shape="644.30,206.11 756.50,-0.79"/>
    </edge>
    <edge id="128" from="119" to="127" priority="-1">
        <lane id="128_0" index="0" speed="13.00" length="124.88" width="3.30" shape="1007.75,1000.75 981.25,878.71"/>
    </edge>
    <edge id="1281" from="1224" to="1280" priority="-1">
        <lane id="1281_0" index="0" speed="13.00" length="237.97" width="3.30" shape="220.73,355.18 359.62,548.41"/>
    </edge>
    <edge id="1285" from="1224" to="1284" priority="-1">
        <lane id="1285_0" index="0" speed="13.00" length="161.41" width="3.30" shape="211.60,338.39 206.85,177.05"/>
    </edge>
    <edge id="1291" from="1224" to="1290" priority="-1">
        <lane id="1291_0" index="0" speed="13.00" length="231.84" width="3.30" shape="204.22,344.94 -0.77,236.63"/>
    </edge>
    <edge id="1297" from="1224" to="1296" priority="-1">
        <lane id="1297_0" index="0" speed="13.00" length="219.66" width="3.30" shape="210.15,356.35 91.74,541.36"/>
    </edge>
    <edge id="13" from="1" to="12" priority="-1">
        <lane id="13_0" index="0" speed="13.00" length="157.43" width="3.30" shape="1171.23,1137.57 1318.56,1193.05"/>
    </edge>
    <edge id="1317" from="691" to="1316" priority="-1">
        <lane id="1317_0" index="0" speed="13.00" length="137.81" width="3.30" shape="493.45,857.69 408.93,748.83"/>
    </edge>
    <edge id="1335" from="691" to="1334" priority="-1">
        <lane id="1335_0" index="0" speed="13.00" length="101.68" width="3.30" shape="492.71,867.93 398.20,905.46"/>
    </edge>
    <edge id="1337" from="1115" to="1334" priority="-1">
        <lane id="1337_0" index="0" speed="13.00" length="171.85" width="3.30" shape="238.66,970.00 396.70,902.51"/>
    </edge>
    <edge id="1347" from="1252" to="1346" priority="-1">
        <lane id="1347_0" index="0" speed="13.00" length="131.36" width="3.30" shape="947.55,1545.00 1001.34,1425.16"/>
    </edge>
    <edge id="1351" from="1252" to="1350" priority="-1">
        <lane id="1351_0" index="0" speed="13.00" length="196.45" width="3.30" shape="938.47,1555.04 744.22,1525.71"/>
    </edge>
    <edge id="1354" from="1263" to="1353" priority="-1">
        <lane id="1354_0" index="0" speed="13.00" length="117.09" width="3.30" shape="1578.52,1002.52 1695.61,1003.47"/>
    </edge>
    <edge id="1362" from="1263" to="1361" priority="-1">
        <lane id="1362_0" index="0" speed="13.00" length="223.53" width="3.30" shape="1574.28,1011.89 1647.28,1223.17"/>
    </edge>
    <edge id="142" from="119" to="141" priority="-1">
        <lane id="142_0" index="0" speed="13.00" length="158.16" width="3.30" shape="1005.89,1018.14 916.38,1148.54"/>
    </edge>
    <edge id="149" from="127" to="148" priority="-1">
        <lane id="149_0" index="0" speed="13.00" length="232.55" width="3.30" shape="988.35,867.73 1218.44,833.94"/>
    </edge>
    <edge id="153" from="127" to="152" priority="-1">
        <lane id="153_0" index="0" speed="13.00" length="215.08" width="3.30" shape="974.34,865.20 832.58,703.44"/>
    </edge>
    <edge id="159" from="127" to="158" priority="-1">
        <lane id="159_0" index="0" speed="13.00" length="114.00" width="3.30" shape="974.15,875.46 870.45,922.80"/>
    </edge>
    <edge id="160" from="141" to="158" priority="-1">
        <lane id="160_0" index="0" speed="13.00" length="215.10" width="3.30" shape="904.43,1146.04 864.13,934.74"/>
    </edge>
    <edge id="164" from="141" to="163" priority="-1">
        <lane id="164_0" index="0" speed="13.00" length="161.23" width="3.30" shape="903.51,1166.77 808.47,1297.02"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" speed="13.00" length="115.80" width="3.30" shape="1157.69,1127.22 1114.87,1019.63"/>
    </edge>
    <edge id="170" from="141" to="169" priority="-1">
        <lane id="170_0" index="0" speed="13.00" length="190.11" width="3.30" shape="898.75,1156.26 716.87,1100.88"/>
    </edge>
    <edge id="200" from="141" to="199" priority="-1">
        <lane id="200_0" index="0" speed="13.00" length="120.10" width="3.30" shape="913.17,1166.71 951.82,1280.42"/>
    </edge>
    <edge id="202" from="6" to="201" priority="-1">
        <lane id="202_0" index="0" speed="13.00" length="119.21" width="3.30" shape="1236.44,1028.16 1352.95,1002.94"/>
    </edge>
    <edge id="209" from="2" to="208" priority="-1">
        <lane id="209_0" index="0" speed="13.00" length="223.69" width="3.30" shape="1153.72,1237.74 1375.67,1265.51"/>
    </edge>
    <edge id="210" from="2" to="199" priority="-1">
        <lane id="210_0" index="0" speed="13.00" length="184.06" width="3.30" shape="1138.25,1242.08 960.13,1288.45"/>
    </edge>
    <edge id="224" from="2" to="223" priority="-1">
        <lane id="224_0" index="0" speed="13.00" length="122.49" width="3.30" shape="1147.52,1246.62 1148.62,1369.10"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="13.00" length="88.15" width="3.30" shape="1163.35,1144.42 1148.67,1231.34"/>
    </edge>
    <edge id="327" from="148" to="201" priority="-1">
        <lane id="327_0" index="0" speed="13.00" length="201.63" width="3.30" shape="1230.47,837.93 1357.82,994.26"/>
    </edge>
    <edge id="330" from="158" to="169" priority="-1">
        <lane id="330_0" index="0" speed="13.00" length="213.18" width="3.30" shape="857.85,932.96 714.03,1090.33"/>
    </edge>
    <edge id="354" from="158" to="353" priority="-1">
        <lane id="354_0" index="0" speed="13.00" length="138.13" width="3.30" shape="857.00,920.52 750.99,831.96"/>
    </edge>
    <edge id="457" from="169" to="163" priority="-1">
        <lane id="457_0" index="0" speed="13.00" length="207.01" width="3.30" shape="712.70,1105.62 797.35,1294.53"/>
    </edge>
    <edge id="459" from="169" to="458" priority="-1">
        <lane id="459_0" index="0" speed="13.00" length="175.21" width="3.30" shape="701.84,1104.06 587.38,1236.72"/>
    </edge>
    <edge id="462" from="201" to="461" priority="-1">
        <lane id="462_0" index="0" speed="13.00" length="196.58" width="3.30" shape="1368.03,1000.95 1564.61,1001.86"/>
    </edge>
    <edge id="471" from="208" to="470" priority="-1">
        <lane id="471_0" index="0" speed="13.00" length="192.56" width="3.30" shape="1393.83,1266.63 1586.38,1269.14"/>
    </edge>
    <edge id="473" from="208" to="472" priority="-1">
        <lane id="473_0" index="0" speed="13.00" length="179.72" width="3.30" shape="1390.82,1275.94 1493.18,1423.67"/>
    </edge>
    <edge id="485" from="208" to="484" priority="-1">
        <lane id="485_0" index="0" speed="13.00" length="110.42" width="3.30" shape="1381.66,1278.76 1347.20,1383.66"/>
    </edge>
    <edge id="547" from="208" to="546" priority="-1">
        <lane id="547_0" index="0" speed="13.00" length="112.26" width="3.30" shape="1383.45,1259.96 1406.63,1150.11"/>
    </edge>
    <edge id="651" from="152" to="353" priority="-1">
        <lane id="651_0" index="0" speed="13.00" length="138.39" width="3.30" shape="825.18,704.03 751.58,821.22"/>
    </edge>
    <edge id="653" from="152" to="652" priority="-1">
        <lane id="653_0" index="0" speed="13.00" length="212.30" width="3.30" shape="820.93,687.30 709.05,506.87"/>
    </edge>
    <edge id="655" from="152" to="654" priority="-1">
        <lane id="655_0" index="0" speed="13.00" length="138.18" width="3.30" shape="829.99,684.75 870.46,552.63"/>
    </edge>
    <edge id="667" from="353" to="666" priority="-1">
        <lane id="667_0" index="0" speed="13.00" length="146.71" width="3.30" shape="743.11,832.59 646.82,943.28"/>
    </edge>
    <edge id="668" from="163" to="458" priority="-1">
        <lane id="668_0" index="0" speed="13.00" length="208.74" width="3.30" shape="789.27,1303.87 588.51,1246.68"/>
    </edge>
    <edge id="669" from="163" to="199" priority="-1">
        <lane id="669_0" index="0" speed="13.00" length="133.81" width="3.30" shape="811.60,1302.43 944.62,1287.87"/>
    </edge>
    <edge id="671" from="458" to="670" priority="-1">
        <lane id="671_0" index="0" speed="13.00" length="185.37" width="3.30" shape="573.77,1237.78 452.03,1098.00"/>
    </edge>
    <edge id="675" from="12" to="546" priority="-1">
        <lane id="675_0" index="0" speed="13.00" length="93.76" width="3.30" shape="1320.00,1192.91 1399.83,1143.74"/>
    </edge>
    <edge id="678" from="470" to="472" priority="-1">
        <lane id="678_0" index="0" speed="13.00" length="172.32" width="3.30" shape="1590.58,1276.61 1503.11,1425.08"/>
    </edge>
    <edge id="681" from="484" to="223" priority="-1">
        <lane id="681_0" index="0" speed="13.00" length="176.87" width="3.30" shape="1331.97,1390.26 1155.50,1378.40"/>
    </edge>
    <edge id="688" from="666" to="670" priority="-1">
        <lane id="688_0" index="0" speed="13.00" length="220.45" width="3.30" shape="632.50,956.79 455.37,1088.02"/>
    </edge>
    <edge id="692" from="666" to="691" priority="-1">
        <lane id="692_0" index="0" speed="13.00" length="144.33" width="3.30" shape="627.74,945.33 505.42,868.71"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" speed="13.00" length="105.89" width="3.30" shape="1167.33,1126.66 1225.05,1037.88"/>
    </edge>
    <edge id="762" from="666" to="761" priority="-1">
        <lane id="762_0" index="0" speed="13.00" length="195.30" width="3.30" shape="634.53,939.00 593.60,748.04"/>
    </edge>
    <edge id="777" from="691" to="761" priority="-1">
        <lane id="777_0" index="0" speed="13.00" length="137.41" width="3.30" shape="503.52,855.58 584.79,744.77"/>
    </edge>
    <edge id="786" from="761" to="785" priority="-1">
        <lane id="786_0" index="0" speed="13.00" length="103.49" width="3.30" shape="588.41,732.06 537.99,641.68"/>
    </edge>
    <edge id="799" from="148" to="798" priority="-1">
        <lane id="799_0" index="0" speed="13.00" length="107.98" width="3.30" shape="1223.24,827.77 1212.29,720.35"/>
    </edge>
    <edge id="803" from="785" to="652" priority="-1">
        <lane id="803_0" index="0" speed="13.00" length="200.67" width="3.30" shape="541.57,628.49 698.60,503.54"/>
    </edge>
    <edge id="817" from="798" to="816" priority="-1">
        <lane id="817_0" index="0" speed="13.00" length="157.69" width="3.30" shape="1203.84,712.55 1054.97,660.53"/>
    </edge>
    <edge id="819" from="798" to="818" priority="-1">
        <lane id="819_0" index="0" speed="13.00" length="195.08" width="3.30" shape="1210.29,705.00 1181.73,512.02"/>
    </edge>
    <edge id="821" from="654" to="816" priority="-1">
        <lane id="821_0" index="0" speed="13.00" length="190.01" width="3.30" shape="882.40,548.26 1042.27,650.95"/>
    </edge>
    <edge id="833" from="654" to="832" priority="-1">
        <lane id="833_0" index="0" speed="13.00" length="195.28" width="3.30" shape="878.45,536.29 987.61,374.36"/>
    </edge>
    <edge id="848" from="816" to="818" priority="-1">
        <lane id="848_0" index="0" speed="13.00" length="185.47" width="3.30" shape="1051.71,648.27 1173.15,508.09"/>
    </edge>
    <edge id="952" from="832" to="818" priority="-1">
        <lane id="952_0" index="0" speed="13.00" length="215.03" width="3.30" shape="1002.21,369.00 1176.52,494.92"/>
    </edge>
    <edge id="956" from="832" to="955" priority="-1">
        <lane id="956_0" index="0" speed="13.00" length="182.96" width="3.30" shape="984.32,368.95 802.61,390.38"/>
    </edge>
    <edge id="971" from="652" to="955" priority="-1">
        <lane id="971_0" index="0" speed="13.00" length="124.15" width="3.30" shape="709.43,492.98 786.76,395.84"/>
    </edge>
    <edge id="973" from="955" to="654" priority="-1">
        <lane id="973_0" index="0" speed="13.00" length="156.47" width="3.30" shape="799.36,397.06 871.54,535.89"/>
    </edge>

    <junction id="1" type="right_before_left" x="1163.06" y="1136.26" incLanes="-13_0 -7_0 -17_0 -3_0" intLanes=":1_0_0 :1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0" shape="1169.48,1142.20 1171.81,1136.02 1170.11,1134.66 1169.86,1133.65 1170.00,1132.43 1170.54,1131.00 1171.48,1129.35 1165.95,1125.76 1164.57,1127.21 1163.94,1127.34 1163.35,1127.09 1162.80,1126.44 1162.29,1125.39 1156.16,1127.83 1157.44,1131.03 1158.36,1133.47 1158.92,1135.55 1159.12,1137.67 1158.97,1140.22 1158.47,1143.60 1164.98,1144.70 1165.78,1142.67 1166.44,1142.10 1167.28,1141.84 1168.29,1141.87">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="1089" type="right_before_left" x="565.47" y="410.46" incLanes="1090_0 -1105_0 1267_0" intLanes=":1089_0_0 :1089_1_0 :1089_2_0 :1089_3_0 :1089_4_0 :1089_5_0" shape="569.66,417.02 573.19,411.44 560.75,403.65 557.27,409.26 558.89,410.79 559.22,411.64 559.23,412.56 558.91,413.54 558.27,414.57 563.56,418.53 565.45,416.74 566.45,416.33 567.48,416.24 568.56,416.47">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="1093" type="right_before_left" x="287.18" y="1131.84" incLanes="1094_0 -1116_0 -1110_0" intLanes=":1093_0_0 :1093_1_0 :1093_2_0 :1093_3_0 :1093_4_0 :1093_5_0" shape="294.88,1133.30 293.26,1126.90 290.86,1126.66 289.79,1125.87 288.82,1124.63 287.93,1122.95 287.14,1120.82 280.85,1122.82 281.10,1124.80 280.81,1125.36 280.24,1125.64 279.40,1125.64 278.27,1125.35 276.16,1131.61 280.01,1132.94 282.95,1133.89 285.44,1134.44 287.96,1134.55 290.95,1134.18">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="1104" type="right_before_left" x="444.67" y="335.48" incLanes="-1221_0 1105_0 -1223_0 -1225_0" intLanes=":1104_0_0 :1104_1_0 :1104_2_0 :1104_3_0 :1104_4_0 :1104_5_0 :1104_6_0 :1104_7_0 :1104_8_0 :1104_9_0 :1104_10_0 :1104_11_0" shape="443.98,347.72 450.43,346.31 450.33,344.37 450.63,343.91 451.18,343.77 451.95,343.97 452.97,344.51 456.45,338.90 453.77,336.77 453.18,335.82 453.08,334.94 453.47,334.13 454.36,333.39 450.90,327.77 448.33,329.38 446.38,330.56 444.69,331.40 442.91,331.96 440.70,332.32 437.70,332.55 438.06,339.14 440.49,340.00 441.53,341.18 442.46,342.86 443.28,345.04">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="1109" type="dead_end" x="55.05" y="1053.68" incLanes="1110_0" intLanes="" shape="55.05,1053.68 53.99,1056.81 55.05,1053.68"/>
    <junction id="1115" type="right_before_left" x="236.55" y="972.70" incLanes="1116_0 -1337_0" intLanes=":1115_0_0 :1115_1_0" shape="234.31,976.55 240.60,974.55 238.01,968.48 235.15,970.43 234.33,971.68 233.91,973.12 233.91,974.74">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1122" type="dead_end" x="1664.32" y="1547.70" incLanes="1123_0" intLanes="" shape="1664.32,1547.70 1666.20,1544.98 1664.32,1547.70"/>
    <junction id="1130" type="right_before_left" x="1354.58" y="1551.85" incLanes="-1248_0 -1238_0 1131_0 -1237_0" intLanes=":1130_0_0 :1130_1_0 :1130_2_0 :1130_3_0 :1130_4_0 :1130_5_0 :1130_6_0 :1130_7_0 :1130_8_0 :1130_9_0 :1130_10_0 :1130_11_0" shape="1353.24,1558.81 1359.56,1556.89 1359.61,1554.22 1360.25,1552.80 1361.31,1551.32 1362.78,1549.79 1364.66,1548.19 1360.61,1542.98 1358.83,1543.90 1358.18,1543.82 1357.69,1543.39 1357.35,1542.60 1357.18,1541.44 1350.60,1541.89 1350.39,1545.35 1349.92,1546.52 1349.21,1547.33 1348.25,1547.76 1347.04,1547.82 1346.42,1554.39 1349.69,1555.12 1350.95,1555.76 1351.96,1556.59 1352.72,1557.60">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="1150" type="right_before_left" x="1189.13" y="1536.09" incLanes="1237_0 1151_0 -1249_0 -1253_0" intLanes=":1150_0_0 :1150_1_0 :1150_2_0 :1150_3_0 :1150_4_0 :1150_5_0 :1150_6_0 :1150_7_0 :1150_8_0 :1150_9_0 :1150_10_0 :1150_11_0" shape="1200.02,1540.44 1200.64,1533.87 1198.75,1533.35 1198.38,1532.90 1198.39,1532.31 1198.78,1531.59 1199.56,1530.73 1195.01,1525.95 1192.62,1527.69 1191.68,1527.91 1190.91,1527.70 1190.31,1527.06 1189.89,1525.99 1183.50,1527.67 1183.85,1530.71 1183.58,1531.81 1183.00,1532.62 1182.12,1533.15 1180.94,1533.39 1181.44,1539.97 1185.39,1539.71 1188.32,1539.59 1190.73,1539.62 1193.15,1539.77 1196.07,1540.05">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="119" type="right_before_left" x="1010.97" y="1007.82" incLanes="120_0 -128_0 -126_0 -142_0" intLanes=":119_0_0 :119_1_0 :119_2_0 :119_3_0 :119_4_0 :119_5_0 :119_6_0 :119_7_0 :119_8_0 :119_9_0 :119_10_0 :119_11_0" shape="1016.98,1011.77 1017.67,1005.21 1015.33,1004.41 1014.41,1003.62 1013.64,1002.58 1013.03,1001.27 1012.58,999.70 1006.13,1001.10 1005.75,1003.39 1004.84,1004.29 1003.45,1005.02 1001.59,1005.60 999.26,1006.01 1000.10,1012.56 1002.06,1012.64 1002.51,1013.00 1002.62,1013.57 1002.39,1014.35 1001.81,1015.34 1007.25,1019.08 1009.00,1016.72 1010.70,1014.81 1012.35,1013.37 1013.94,1012.38 1015.49,1011.85">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="12" type="right_before_left" x="1319.49" y="1195.17" incLanes="-675_0 13_0" intLanes=":12_0_0 :12_1_0" shape="1322.60,1197.13 1319.14,1191.51 1316.81,1197.69 1318.80,1198.13 1319.77,1198.12 1320.73,1197.95 1321.67,1197.62">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1216" type="right_before_left" x="1452.45" y="1475.76" incLanes="1217_0 1238_0" intLanes=":1216_0_0 :1216_1_0" shape="1451.21,1470.56 1447.11,1475.73 1451.16,1480.95 1453.00,1479.22 1454.11,1477.50 1454.49,1475.77 1454.13,1474.04 1453.04,1472.30">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1220" type="right_before_left" x="484.81" y="518.33" incLanes="1228_0 -1267_0 1221_0" intLanes=":1220_0_0 :1220_1_0 :1220_2_0 :1220_3_0 :1220_4_0 :1220_5_0" shape="484.18,525.09 490.22,522.43 489.94,519.57 490.40,517.82 491.26,515.87 492.52,513.70 494.17,511.33 488.89,507.38 487.46,508.72 486.88,508.80 486.38,508.49 485.96,507.78 485.63,506.67 479.19,508.09 479.97,511.79 480.53,514.54 481.06,516.79 481.72,519.00 482.70,521.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="1222" type="right_before_left" x="641.69" y="214.38" incLanes="-1271_0 -1279_0 -1277_0 1223_0" intLanes=":1222_0_0 :1222_1_0 :1222_2_0 :1222_3_0 :1222_4_0 :1222_5_0 :1222_6_0 :1222_7_0 :1222_8_0 :1222_9_0 :1222_10_0 :1222_11_0" shape="649.44,219.22 650.67,212.73 648.70,211.92 648.20,211.29 648.03,210.50 648.18,209.56 648.65,208.47 642.85,205.32 640.67,207.66 639.25,208.19 637.60,208.29 635.74,207.95 633.65,207.19 630.97,213.22 632.62,214.36 632.86,214.96 632.71,215.60 632.16,216.26 631.22,216.94 634.67,222.56 637.49,220.84 639.72,219.62 641.69,218.87 643.74,218.57 646.21,218.70">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="1224" type="right_before_left" x="213.53" y="348.00" incLanes="-1281_0 1225_0 -1285_0 -1291_0 -1297_0" intLanes=":1224_0_0 :1224_1_0 :1224_2_0 :1224_3_0 :1224_4_0 :1224_5_0 :1224_6_0 :1224_7_0 :1224_8_0 :1224_9_0 :1224_10_0 :1224_11_0 :1224_12_0 :1224_13_0 :1224_14_0 :1224_15_0 :1224_16_0 :1224_17_0 :1224_18_0 :1224_19_0" shape="216.71,358.07 222.07,354.21 221.21,352.38 221.31,351.72 221.77,351.23 222.57,350.90 223.73,350.75 223.37,344.16 221.34,344.09 219.66,343.66 218.35,342.86 217.39,341.69 216.79,340.15 216.55,338.24 209.95,338.43 209.62,340.45 209.16,340.97 208.48,341.16 207.61,341.02 206.53,340.56 203.45,346.40 206.12,348.47 206.77,349.64 206.96,350.90 206.70,352.24 205.98,353.68 211.54,357.24 213.07,355.83 213.91,355.76 214.79,356.11 215.73,356.88">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000000000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11101111000000000000" foes="11101111110011100000" cont="0"/>
        <request index="3"  response="11000110001100000000" foes="11000110001111100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000000000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011000000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000011110000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000011100111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00110000000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000111100000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000111001110000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="00000000110001100011" foes="11100000110001100111" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110011100000000" foes="00001110111111001110" cont="0"/>
        <request index="19" response="00001100011000110000" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="1247" type="dead_end" x="1395.44" y="1686.67" incLanes="1248_0" intLanes="" shape="1395.44,1686.67 1398.60,1685.72 1395.44,1686.67"/>
    <junction id="125" type="dead_end" x="889.94" y="1023.49" incLanes="126_0" intLanes="" shape="889.94,1023.49 890.36,1026.76 889.94,1023.49"/>
    <junction id="1252" type="right_before_left" x="945.15" y="1554.38" incLanes="1253_0 -1347_0 -1351_0" intLanes=":1252_0_0 :1252_1_0 :1252_2_0 :1252_3_0 :1252_4_0 :1252_5_0" shape="954.91,1556.96 954.42,1550.38 952.38,1550.14 951.84,1549.69 951.60,1549.02 951.68,1548.13 952.07,1547.03 946.05,1544.32 945.05,1546.27 944.00,1547.82 942.90,1548.99 941.73,1549.76 940.50,1550.15 939.21,1550.15 938.22,1556.67 941.75,1557.17 944.37,1557.44 946.54,1557.52 948.72,1557.44 951.36,1557.24">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="1263" type="right_before_left" x="1569.84" y="1004.09" incLanes="-1362_0 -1354_0 1264_0" intLanes=":1263_0_0 :1263_1_0 :1263_2_0 :1263_3_0 :1263_4_0 :1263_5_0" shape="1569.60,1013.51 1575.84,1011.35 1575.53,1009.18 1575.82,1008.42 1576.41,1007.88 1577.30,1007.56 1578.48,1007.47 1578.54,1000.87 1574.48,1000.89 1571.41,1001.15 1568.92,1001.78 1566.62,1002.91 1564.10,1004.70 1560.97,1007.28 1565.24,1012.32 1567.08,1011.30 1567.86,1011.32 1568.53,1011.70 1569.12,1012.43">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="127" type="right_before_left" x="981.14" y="870.45" incLanes="128_0 -149_0 -153_0 -159_0" intLanes=":127_0_0 :127_1_0 :127_2_0 :127_3_0 :127_4_0 :127_5_0 :127_6_0 :127_7_0 :127_8_0 :127_9_0 :127_10_0 :127_11_0" shape="979.63,879.06 986.08,877.66 985.99,875.12 986.35,874.17 986.98,873.44 987.89,872.92 989.07,872.62 988.11,866.09 984.47,866.00 982.76,865.47 981.12,864.62 979.56,863.44 978.06,861.93 973.10,866.28 974.16,868.14 974.17,868.96 973.83,869.70 973.14,870.36 972.10,870.95 974.84,876.96 977.13,876.39 978.01,876.58 978.72,877.09 979.27,877.92">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="1270" type="dead_end" x="861.09" y="256.24" incLanes="1271_0" intLanes="" shape="861.09,256.24 861.71,253.00 861.09,256.24"/>
    <junction id="1276" type="dead_end" x="432.97" y="121.52" incLanes="1277_0" intLanes="" shape="432.97,121.52 431.63,124.54 432.97,121.52"/>
    <junction id="1278" type="dead_end" x="757.95" y="0.00" incLanes="1279_0" intLanes="" shape="757.95,0.00 755.05,-1.57 757.95,0.00"/>
    <junction id="1280" type="dead_end" x="358.28" y="549.37" incLanes="1281_0" intLanes="" shape="358.28,549.37 360.96,547.45 358.28,549.37"/>
    <junction id="1284" type="dead_end" x="208.50" y="177.00" incLanes="1285_0" intLanes="" shape="208.50,177.00 205.20,177.10 208.50,177.00"/>
    <junction id="1290" type="dead_end" x="0.00" y="235.17" incLanes="1291_0" intLanes="" shape="-0.00,235.17 -1.54,238.09 -0.00,235.17"/>
    <junction id="1296" type="dead_end" x="90.35" y="540.47" incLanes="1297_0" intLanes="" shape="90.35,540.47 93.13,542.25 90.35,540.47"/>
    <junction id="1316" type="dead_end" x="410.23" y="747.82" incLanes="1317_0" intLanes="" shape="410.23,747.82 407.63,749.85 410.23,747.82"/>
    <junction id="1334" type="right_before_left" x="397.47" y="903.97" incLanes="1335_0 1337_0" intLanes=":1334_0_0 :1334_1_0" shape="398.81,906.99 396.38,900.86 396.05,900.99 398.64,907.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1346" type="dead_end" x="1002.85" y="1425.83" incLanes="1347_0" intLanes="" shape="1002.85,1425.83 999.84,1424.48 1002.85,1425.83"/>
    <junction id="1350" type="dead_end" x="744.46" y="1524.08" incLanes="1351_0" intLanes="" shape="744.46,1524.08 743.97,1527.34 744.46,1524.08"/>
    <junction id="1353" type="dead_end" x="1695.60" y="1005.12" incLanes="1354_0" intLanes="" shape="1695.60,1005.12 1695.62,1001.82 1695.60,1005.12"/>
    <junction id="1361" type="dead_end" x="1645.72" y="1223.71" incLanes="1362_0" intLanes="" shape="1645.72,1223.71 1648.84,1222.63 1645.72,1223.71"/>
    <junction id="141" type="right_before_left" x="908.28" y="1157.43" incLanes="-200_0 142_0 -160_0 -170_0 -164_0" intLanes=":141_0_0 :141_1_0 :141_2_0 :141_3_0 :141_4_0 :141_5_0 :141_6_0 :141_7_0 :141_8_0 :141_9_0 :141_10_0 :141_11_0 :141_12_0 :141_13_0 :141_14_0 :141_15_0 :141_16_0 :141_17_0 :141_18_0 :141_19_0" shape="908.49,1168.30 914.74,1166.17 914.04,1163.42 913.82,1160.66 914.09,1157.88 914.83,1155.09 916.05,1152.29 917.74,1149.48 912.30,1145.74 910.96,1147.14 910.42,1147.23 909.96,1146.93 909.58,1146.22 909.29,1145.11 902.81,1146.35 903.05,1149.74 902.75,1150.81 902.18,1151.46 901.32,1151.70 900.19,1151.52 898.26,1157.83 900.45,1159.13 900.88,1160.04 900.87,1161.13 900.41,1162.40 899.51,1163.85 904.84,1167.74 906.29,1166.37 906.93,1166.27 907.51,1166.55 908.03,1167.23">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000000000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11100111000000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="11000110001100000000" foes="11000110011111100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000000000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011000000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000011110000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000011101111" foes="11001110000011101111" cont="0"/>
        <request index="11" response="00110000000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000111100000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000111001110000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="00000000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110011100000000" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000110000" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="148" type="right_before_left" x="1225.59" y="834.55" incLanes="-327_0 -799_0 149_0" intLanes=":148_0_0 :148_1_0 :148_2_0 :148_3_0 :148_4_0 :148_5_0" shape="1226.63,841.06 1231.74,836.89 1230.39,835.15 1229.49,833.76 1228.93,832.50 1228.60,831.15 1228.38,829.48 1228.16,827.27 1221.59,827.94 1221.39,830.12 1220.94,830.93 1220.26,831.57 1219.34,832.03 1218.20,832.30 1219.15,838.83 1222.23,838.75 1223.55,839.02 1224.72,839.49 1225.75,840.17">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="152" type="right_before_left" x="828.27" y="696.01" incLanes="153_0 -655_0 -653_0 -651_0" intLanes=":152_0_0 :152_1_0 :152_2_0 :152_3_0 :152_4_0 :152_5_0 :152_6_0 :152_7_0 :152_8_0 :152_9_0 :152_10_0 :152_11_0" shape="831.34,704.53 836.31,700.18 835.06,698.41 834.20,696.42 833.74,694.21 833.67,691.76 834.00,689.10 834.72,686.20 828.41,684.27 827.53,686.02 827.01,686.29 826.44,686.16 825.81,685.63 825.13,684.70 819.52,688.17 820.91,690.72 821.84,693.12 822.32,695.39 822.33,697.53 821.89,699.53 820.99,701.40 826.58,704.91 828.05,703.36 828.83,703.12 829.64,703.23 830.48,703.70">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="158" type="right_before_left" x="863.77" y="924.03" incLanes="160_0 159_0 -354_0 -330_0" intLanes=":158_0_0 :158_1_0 :158_2_0 :158_3_0 :158_4_0 :158_5_0 :158_6_0 :158_7_0 :158_8_0 :158_9_0 :158_10_0 :158_11_0" shape="862.51,935.05 869.00,933.81 868.64,931.37 868.57,929.27 868.78,927.51 869.28,926.09 870.07,925.02 871.14,924.30 868.40,918.29 865.66,918.95 864.29,918.84 862.92,918.43 861.54,917.72 860.17,916.72 855.94,921.79 857.11,923.80 857.04,925.03 856.53,926.41 855.58,927.94 854.19,929.62 859.07,934.07 860.65,932.87 861.28,932.84 861.80,933.20 862.21,933.93">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="16" type="dead_end" x="1116.41" y="1019.02" incLanes="17_0" intLanes="" shape="1116.41,1019.02 1113.34,1020.24 1116.41,1019.02"/>
    <junction id="163" type="right_before_left" x="800.38" y="1305.32" incLanes="-669_0 164_0 457_0 -668_0" intLanes=":163_0_0 :163_1_0 :163_2_0 :163_3_0 :163_4_0 :163_5_0 :163_6_0 :163_7_0 :163_8_0 :163_9_0 :163_10_0 :163_11_0" shape="812.14,1307.35 811.43,1300.79 809.48,1300.67 809.03,1300.31 808.94,1299.74 809.20,1298.97 809.81,1297.99 804.48,1294.10 802.33,1296.15 801.36,1296.38 800.46,1296.07 799.63,1295.23 798.86,1293.85 792.83,1296.55 793.31,1298.46 793.10,1299.02 792.58,1299.31 791.75,1299.34 790.62,1299.11 788.81,1305.46 793.64,1306.80 797.28,1307.65 800.34,1308.08 803.43,1308.14 807.16,1307.87">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="169" type="right_before_left" x="706.59" y="1096.03" incLanes="-457_0 170_0 330_0 -459_0" intLanes=":169_0_0 :169_1_0 :169_2_0 :169_3_0 :169_4_0 :169_5_0 :169_6_0 :169_7_0 :169_8_0 :169_9_0 :169_10_0 :169_11_0" shape="708.18,1107.65 714.20,1104.95 713.72,1103.05 713.93,1102.50 714.45,1102.22 715.27,1102.21 716.39,1102.46 718.32,1096.15 715.41,1094.85 714.67,1094.09 714.39,1093.28 714.59,1092.39 715.25,1091.44 710.38,1086.99 698.09,1100.83 703.09,1105.14 704.81,1104.07 705.67,1104.25 706.51,1104.91 707.35,1106.04">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="199" type="right_before_left" x="952.87" y="1288.63" incLanes="210_0 200_0 669_0" intLanes=":199_0_0 :199_1_0 :199_2_0 :199_3_0 :199_4_0 :199_5_0" shape="960.54,1290.04 958.88,1283.66 956.55,1283.69 955.57,1283.22 954.72,1282.43 953.99,1281.32 953.38,1279.89 947.13,1282.01 947.41,1284.16 947.11,1284.96 946.51,1285.57 945.62,1285.99 944.45,1286.23 945.16,1292.79 948.47,1292.43 950.92,1292.14 952.93,1291.84 954.92,1291.44 957.32,1290.87">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="2" type="right_before_left" x="1145.80" y="1238.41" incLanes="-224_0 -209_0 3_0 -210_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0 :2_11_0" shape="1142.57,1246.67 1149.17,1246.61 1149.59,1244.19 1150.13,1243.39 1150.90,1242.87 1151.89,1242.62 1153.10,1242.65 1153.92,1236.10 1151.61,1235.36 1150.87,1234.71 1150.40,1233.87 1150.21,1232.84 1150.29,1231.62 1143.78,1230.52 1142.64,1233.60 1141.65,1234.83 1140.38,1235.85 1138.83,1236.67 1137.00,1237.29 1138.67,1243.68 1140.82,1243.56 1141.58,1243.92 1142.12,1244.56 1142.45,1245.47">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="201" type="right_before_left" x="1362.47" y="1002.57" incLanes="-462_0 327_0 202_0" intLanes=":201_0_0 :201_1_0 :201_2_0 :201_3_0 :201_4_0 :201_5_0" shape="1368.01,1005.90 1368.04,999.30 1365.27,998.61 1363.81,997.77 1362.29,996.58 1360.72,995.07 1359.10,993.21 1353.98,997.38 1354.95,999.20 1354.90,999.92 1354.49,1000.51 1353.73,1000.98 1352.60,1001.33 1354.00,1007.78 1356.94,1007.12 1359.13,1006.62 1360.94,1006.26 1362.77,1006.04 1365.00,1005.92">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="208" type="right_before_left" x="1383.41" y="1268.14" incLanes="-473_0 -471_0 -547_0 209_0 -485_0" intLanes=":208_0_0 :208_1_0 :208_2_0 :208_3_0 :208_4_0 :208_5_0 :208_6_0 :208_7_0 :208_8_0 :208_9_0 :208_10_0 :208_11_0 :208_12_0 :208_13_0 :208_14_0 :208_15_0 :208_16_0 :208_17_0 :208_18_0 :208_19_0" shape="1386.75,1278.76 1392.18,1275.00 1391.29,1273.08 1391.37,1272.41 1391.82,1271.93 1392.61,1271.66 1393.77,1271.58 1393.86,1264.98 1390.40,1264.50 1389.27,1263.94 1388.55,1263.16 1388.22,1262.18 1388.29,1260.98 1381.84,1259.62 1380.72,1262.26 1379.83,1263.12 1378.73,1263.67 1377.41,1263.93 1375.88,1263.87 1375.06,1270.42 1377.03,1271.40 1377.52,1272.37 1377.66,1273.66 1377.48,1275.28 1376.96,1277.21 1383.23,1279.27 1384.17,1277.53 1384.73,1277.24 1385.35,1277.36 1386.02,1277.86">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000000000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11101111000000000000" foes="11101111110011100000" cont="0"/>
        <request index="3"  response="11000110001100000000" foes="11000110001111100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000000000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100111000000001100" foes="01100111111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000011110000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000011100111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00110000000011000110" foes="01111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000111100000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000111001110000" foes="11100000111011111100" cont="0"/>
        <request index="15" response="00000000110001100011" foes="11100000110001100111" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110111100000000" foes="00001110111111001110" cont="0"/>
        <request index="19" response="00001100011000110000" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="223" type="right_before_left" x="1147.04" y="1376.18" incLanes="1249_0 681_0 224_0" intLanes=":223_0_0 :223_1_0 :223_2_0 :223_3_0 :223_4_0 :223_5_0" shape="1146.03,1385.33 1152.42,1383.65 1152.29,1381.53 1152.65,1380.81 1153.29,1380.33 1154.20,1380.07 1155.39,1380.05 1155.83,1373.46 1152.76,1372.81 1151.68,1372.18 1150.91,1371.35 1150.44,1370.32 1150.27,1369.09 1143.67,1369.15 1143.73,1372.64 1143.86,1375.22 1144.10,1377.34 1144.51,1379.44 1145.14,1381.95">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="353" type="right_before_left" x="746.56" y="826.11" incLanes="354_0 651_0 -667_0" intLanes=":353_0_0 :353_1_0 :353_2_0 :353_3_0 :353_4_0 :353_5_0" shape="749.94,833.23 754.17,828.16 752.58,826.27 752.23,825.28 752.18,824.25 752.43,823.19 752.97,822.10 747.38,818.59 745.86,821.01 744.70,822.78 743.69,824.20 742.61,825.57 741.25,827.18 739.37,829.34 744.35,833.67 746.12,832.31 747.04,832.08 747.98,832.16 748.95,832.54">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="458" type="right_before_left" x="580.14" y="1242.58" incLanes="668_0 459_0 -671_0" intLanes=":458_0_0 :458_1_0 :458_2_0 :458_3_0 :458_4_0 :458_5_0" shape="588.06,1248.27 589.86,1241.92 588.02,1240.98 587.63,1240.34 587.61,1239.60 587.94,1238.75 588.63,1237.80 583.63,1233.48 581.40,1235.40 580.35,1235.78 579.35,1235.75 578.40,1235.34 577.50,1234.53 572.53,1238.86 575.14,1241.76 577.26,1243.79 579.25,1245.20 581.47,1246.25 584.29,1247.18">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="461" type="dead_end" x="1564.60" y="1003.51" incLanes="462_0" intLanes="" shape="1564.60,1003.51 1564.61,1000.21 1564.60,1003.51"/>
    <junction id="470" type="right_before_left" x="1592.05" y="1270.87" incLanes="471_0 -678_0" intLanes=":470_0_0 :470_1_0" shape="1586.40,1267.49 1586.32,1274.09 1592.00,1277.44 1593.45,1274.44 1593.95,1271.98 1593.49,1270.06 1592.08,1268.67 1589.72,1267.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="472" type="right_before_left" x="1497.04" y="1432.13" incLanes="-1123_0 678_0 473_0" intLanes=":472_0_0 :472_1_0 :472_2_0 :472_3_0 :472_4_0 :472_5_0" shape="1500.99,1438.87 1504.74,1433.44 1503.25,1431.59 1503.04,1430.42 1503.19,1429.08 1503.68,1427.58 1504.54,1425.92 1498.85,1422.57 1497.47,1424.12 1496.76,1424.33 1496.03,1424.17 1495.29,1423.64 1494.54,1422.73 1489.12,1426.49 1491.20,1429.51 1492.80,1431.74 1494.24,1433.49 1495.86,1435.06 1498.00,1436.75">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="484" type="right_before_left" x="1343.58" y="1389.38" incLanes="-1131_0 -1217_0 485_0 -681_0 -1151_0" intLanes=":484_0_0 :484_1_0 :484_2_0 :484_3_0 :484_4_0 :484_5_0 :484_6_0 :484_7_0 :484_8_0 :484_9_0 :484_10_0 :484_11_0 :484_12_0 :484_13_0 :484_14_0 :484_15_0 :484_16_0 :484_17_0 :484_18_0 :484_19_0" shape="1341.06,1401.04 1347.65,1400.60 1347.85,1398.66 1348.23,1398.23 1348.80,1398.15 1349.56,1398.44 1350.51,1399.09 1354.61,1393.92 1352.46,1392.07 1350.77,1390.31 1349.56,1388.64 1348.82,1387.06 1348.56,1385.57 1348.76,1384.18 1342.49,1382.12 1340.81,1384.16 1339.32,1384.82 1337.41,1385.23 1335.07,1385.39 1332.30,1385.32 1331.86,1391.90 1333.76,1392.36 1334.13,1392.79 1334.12,1393.36 1333.73,1394.08 1332.95,1394.92 1337.50,1399.71 1339.34,1398.48 1340.02,1398.49 1340.53,1398.92 1340.88,1399.77">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000000000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11100111000000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="11000110011100000000" foes="11000110011111100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000000000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011000000001100" foes="11100011111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000011110000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000011100111" foes="11001110000011101111" cont="0"/>
        <request index="11" response="00110000000011000110" foes="10111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000111100000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000111001110000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="00000000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110011100000000" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011010110000" foes="00001100011010111110" cont="0"/>
    </junction>
    <junction id="546" type="right_before_left" x="1410.65" y="1139.02" incLanes="-1264_0 675_0 547_0" intLanes=":546_0_0 :546_1_0 :546_2_0 :546_3_0 :546_4_0 :546_5_0" shape="1416.70,1138.22 1412.43,1133.18 1409.76,1135.39 1407.72,1136.95 1405.97,1138.13 1404.16,1139.24 1401.94,1140.54 1398.97,1142.34 1402.43,1147.96 1404.23,1147.23 1404.78,1147.36 1405.09,1147.83 1405.17,1148.64 1405.01,1149.77 1411.47,1151.14 1411.99,1148.12 1412.28,1145.76 1412.63,1143.81 1413.30,1142.05 1414.57,1140.27">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="6" type="right_before_left" x="1231.55" y="1030.91" incLanes="-202_0 -120_0 7_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_5_0" shape="1237.49,1033.00 1236.09,1026.55 1233.26,1027.10 1231.14,1027.37 1229.37,1027.40 1227.59,1027.25 1225.44,1026.98 1222.56,1026.65 1221.87,1033.21 1223.84,1033.81 1224.31,1034.36 1224.44,1035.07 1224.22,1035.94 1223.67,1036.98 1229.20,1040.58 1230.50,1038.46 1231.49,1036.78 1232.44,1035.47 1233.58,1034.45 1235.18,1033.65">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="652" type="right_before_left" x="706.39" y="499.45" incLanes="653_0 -971_0 -1090_0 803_0" intLanes=":652_0_0 :652_1_0 :652_2_0 :652_3_0 :652_4_0 :652_5_0 :652_6_0 :652_7_0 :652_8_0 :652_9_0 :652_10_0 :652_11_0" shape="707.65,507.74 713.26,504.26 712.00,501.32 711.85,499.93 712.02,498.58 712.50,497.30 713.30,496.06 708.14,491.95 706.22,493.35 705.07,493.54 703.79,493.38 702.38,492.89 700.84,492.04 697.32,497.62 698.85,499.09 699.07,499.85 698.93,500.63 698.43,501.43 697.57,502.25 701.68,507.42 704.06,506.09 705.10,505.96 706.05,506.20 706.89,506.79">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="654" type="right_before_left" x="874.48" y="545.13" incLanes="-821_0 -833_0 973_0 655_0" intLanes=":654_0_0 :654_1_0 :654_2_0 :654_3_0 :654_4_0 :654_5_0 :654_6_0 :654_7_0 :654_8_0 :654_9_0 :654_10_0 :654_11_0" shape="879.73,552.42 883.29,546.87 881.35,544.80 881.01,543.57 881.10,542.20 881.62,540.69 882.56,539.05 877.08,535.37 875.64,536.81 874.95,536.97 874.28,536.74 873.63,536.13 873.00,535.13 867.15,538.18 868.55,540.91 869.50,543.08 870.00,544.98 870.07,546.92 869.69,549.21 868.88,552.15 875.19,554.08 876.22,552.20 876.91,551.76 877.73,551.65 878.67,551.87">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="666" type="right_before_left" x="638.62" y="950.20" incLanes="667_0 -762_0 -692_0 -688_0" intLanes=":666_0_0 :666_1_0 :666_2_0 :666_3_0 :666_4_0 :666_5_0 :666_6_0 :666_7_0 :666_8_0 :666_9_0 :666_10_0 :666_11_0" shape="648.07,944.37 643.09,940.04 641.51,941.15 640.85,941.03 640.27,940.46 639.78,939.44 639.37,937.97 632.92,939.35 633.01,941.29 632.70,941.75 632.16,941.88 631.38,941.68 630.37,941.14 626.86,946.73 628.58,947.93 629.79,949.05 630.49,950.10 630.68,951.08 630.37,951.98 629.55,952.81 633.48,958.11 636.90,955.55 639.38,953.58 641.33,951.84 643.15,949.97 645.26,947.60">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="670" type="right_before_left" x="448.30" y="1091.20" incLanes="671_0 688_0 -1094_0" intLanes=":670_0_0 :670_1_0 :670_2_0 :670_3_0 :670_4_0 :670_5_0" shape="450.79,1099.08 455.76,1094.74 454.66,1092.80 454.60,1091.89 454.86,1091.00 455.44,1090.16 456.35,1089.35 452.42,1084.04 450.35,1085.59 448.78,1086.72 447.41,1087.55 445.97,1088.21 444.14,1088.81 441.65,1089.48 443.27,1095.88 445.83,1095.80 447.09,1096.19 448.33,1096.86 449.57,1097.83">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="691" type="right_before_left" x="499.90" y="863.30" incLanes="692_0 -777_0 -1317_0 -1335_0" intLanes=":691_0_0 :691_1_0 :691_2_0 :691_3_0 :691_4_0 :691_5_0 :691_6_0 :691_7_0 :691_8_0 :691_9_0 :691_10_0 :691_11_0" shape="504.55,870.11 508.05,864.51 506.48,862.90 506.22,861.95 506.30,860.90 506.73,859.75 507.51,858.50 502.19,854.60 500.60,856.04 499.80,856.23 498.99,856.06 498.18,855.53 497.36,854.65 492.14,858.70 493.09,860.62 493.05,861.44 492.67,862.16 491.95,862.79 490.88,863.33 493.32,869.47 495.36,868.80 497.34,868.44 499.25,868.39 501.08,868.65 502.85,869.22">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="761" type="right_before_left" x="592.84" y="736.60" incLanes="762_0 -786_0 777_0" intLanes=":761_0_0 :761_1_0 :761_2_0 :761_3_0 :761_4_0 :761_5_0" shape="591.99,748.38 598.44,747.00 597.66,743.17 597.10,740.30 596.54,737.96 595.77,735.70 594.57,733.08 592.74,729.64 586.97,732.86 587.45,735.63 587.07,737.34 586.28,739.27 585.08,741.42 583.46,743.80 588.78,747.70 590.19,746.34 590.77,746.26 591.26,746.57 591.67,747.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="785" type="right_before_left" x="536.12" y="634.93" incLanes="786_0 -803_0 -1228_0" intLanes=":785_0_0 :785_1_0 :785_2_0 :785_3_0 :785_4_0 :785_5_0" shape="536.55,642.48 542.31,639.26 541.70,636.94 541.92,635.79 542.48,634.64 543.39,633.50 544.65,632.36 540.54,627.19 538.62,628.17 537.79,628.15 537.04,627.78 536.38,627.07 535.80,626.02 529.76,628.68 531.08,631.68 532.06,633.89 532.91,635.70 533.81,637.48 534.96,639.62">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="798" type="right_before_left" x="1213.31" y="714.11" incLanes="799_0 -819_0 -817_0" intLanes=":798_0_0 :798_1_0 :798_2_0 :798_3_0 :798_4_0 :798_5_0" shape="1210.64,720.51 1217.21,719.85 1215.19,704.27 1208.66,705.24 1208.57,707.29 1208.16,707.88 1207.50,708.17 1206.61,708.17 1205.47,707.88 1203.29,714.11 1205.43,714.96 1207.20,715.90 1208.60,716.92 1209.65,718.03 1210.33,719.23">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="816" type="right_before_left" x="1047.15" y="656.05" incLanes="817_0 -848_0 821_0" intLanes=":816_0_0 :816_1_0 :816_2_0 :816_3_0 :816_4_0 :816_5_0" shape="1054.43,662.09 1056.60,655.86 1054.80,654.79 1054.43,654.11 1054.41,653.34 1054.75,652.47 1055.45,651.51 1050.46,647.19 1047.90,649.47 1046.67,650.05 1045.47,650.26 1044.30,650.10 1043.16,649.57 1039.60,655.12 1042.55,656.98 1044.79,658.29 1046.70,659.25 1048.68,660.06 1051.12,660.94">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="818" type="right_before_left" x="1181.72" y="500.71" incLanes="819_0 952_0 848_0" intLanes=":818_0_0 :818_1_0 :818_2_0 :818_3_0 :818_4_0 :818_5_0" shape="1180.10,512.26 1186.62,511.30 1185.86,507.35 1184.79,503.80 1183.42,500.65 1181.75,497.89 1179.77,495.54 1177.49,493.58 1173.62,498.93 1174.87,500.87 1174.82,502.12 1174.30,503.56 1173.33,505.19 1171.90,507.01 1176.89,511.33 1178.41,510.09 1179.00,510.05 1179.48,510.40 1179.84,511.14">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="832" type="right_before_left" x="995.24" y="366.00" incLanes="-952_0 -956_0 833_0" intLanes=":832_0_0 :832_1_0 :832_2_0 :832_3_0 :832_4_0 :832_5_0" shape="999.31,373.02 1003.18,367.67 999.64,365.31 996.76,363.90 994.13,363.25 991.36,363.18 988.03,363.50 983.74,364.04 984.51,370.59 986.47,370.70 986.93,371.07 987.05,371.65 986.82,372.44 986.25,373.44 991.72,377.13 993.14,375.22 994.50,373.80 995.79,372.87 997.03,372.43 998.20,372.48">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="955" type="right_before_left" x="793.70" y="389.77" incLanes="-973_0 956_0 971_0" intLanes=":955_0_0 :955_1_0 :955_2_0 :955_3_0 :955_4_0 :955_5_0" shape="794.96,399.35 800.82,396.30 800.16,394.13 800.32,393.32 800.82,392.70 801.65,392.27 802.81,392.02 802.03,385.46 797.94,386.02 794.86,386.73 792.43,387.77 790.29,389.33 788.09,391.62 785.46,394.82 790.63,398.93 792.22,397.58 792.96,397.47 793.66,397.72 794.33,398.35">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>

    <connection from="-1090" to="971" fromLane="0" toLane="0" via=":652_6_0" dir="r" state="M"/>
    <connection from="-1090" to="-653" fromLane="0" toLane="0" via=":652_7_0" dir="s" state="="/>
    <connection from="-1090" to="-803" fromLane="0" toLane="0" via=":652_8_0" dir="l" state="="/>
    <connection from="-1094" to="-688" fromLane="0" toLane="0" via=":670_4_0" dir="s" state="M"/>
    <connection from="-1094" to="-671" fromLane="0" toLane="0" via=":670_5_0" dir="l" state="="/>
    <connection from="-1105" to="-1090" fromLane="0" toLane="0" via=":1089_2_0" dir="s" state="M"/>
    <connection from="-1105" to="-1267" fromLane="0" toLane="0" via=":1089_3_0" dir="l" state="="/>
    <connection from="-1110" to="1116" fromLane="0" toLane="0" via=":1093_4_0" dir="r" state="M"/>
    <connection from="-1110" to="-1094" fromLane="0" toLane="0" via=":1093_5_0" dir="s" state="="/>
    <connection from="-1116" to="-1094" fromLane="0" toLane="0" via=":1093_2_0" dir="r" state="M"/>
    <connection from="-1116" to="1110" fromLane="0" toLane="0" via=":1093_3_0" dir="l" state="="/>
    <connection from="-1123" to="-473" fromLane="0" toLane="0" via=":472_0_0" dir="s" state="M"/>
    <connection from="-1123" to="-678" fromLane="0" toLane="0" via=":472_1_0" dir="l" state="="/>
    <connection from="-1131" to="1151" fromLane="0" toLane="0" via=":484_0_0" dir="r" state="M"/>
    <connection from="-1131" to="681" fromLane="0" toLane="0" via=":484_1_0" dir="R" state="="/>
    <connection from="-1131" to="-485" fromLane="0" toLane="0" via=":484_2_0" dir="s" state="="/>
    <connection from="-1131" to="1217" fromLane="0" toLane="0" via=":484_3_0" dir="l" state="="/>
    <connection from="-1151" to="681" fromLane="0" toLane="0" via=":484_16_0" dir="r" state="M"/>
    <connection from="-1151" to="-485" fromLane="0" toLane="0" via=":484_17_0" dir="s" state="="/>
    <connection from="-1151" to="1217" fromLane="0" toLane="0" via=":484_18_0" dir="L" state="="/>
    <connection from="-1151" to="1131" fromLane="0" toLane="0" via=":484_19_0" dir="l" state="="/>
    <connection from="-120" to="202" fromLane="0" toLane="0" via=":6_2_0" dir="s" state="M"/>
    <connection from="-120" to="-7" fromLane="0" toLane="0" via=":6_3_0" dir="l" state="="/>
    <connection from="-1217" to="1131" fromLane="0" toLane="0" via=":484_4_0" dir="r" state="M"/>
    <connection from="-1217" to="1151" fromLane="0" toLane="0" via=":484_5_0" dir="R" state="="/>
    <connection from="-1217" to="681" fromLane="0" toLane="0" via=":484_6_0" dir="s" state="="/>
    <connection from="-1217" to="-485" fromLane="0" toLane="0" via=":484_7_0" dir="l" state="="/>
    <connection from="-1221" to="1225" fromLane="0" toLane="0" via=":1104_0_0" dir="r" state="M"/>
    <connection from="-1221" to="1223" fromLane="0" toLane="0" via=":1104_1_0" dir="L" state="="/>
    <connection from="-1221" to="-1105" fromLane="0" toLane="0" via=":1104_2_0" dir="l" state="="/>
    <connection from="-1223" to="-1105" fromLane="0" toLane="0" via=":1104_6_0" dir="r" state="M"/>
    <connection from="-1223" to="1221" fromLane="0" toLane="0" via=":1104_7_0" dir="R" state="="/>
    <connection from="-1223" to="1225" fromLane="0" toLane="0" via=":1104_8_0" dir="s" state="="/>
    <connection from="-1225" to="1223" fromLane="0" toLane="0" via=":1104_9_0" dir="s" state="M"/>
    <connection from="-1225" to="-1105" fromLane="0" toLane="0" via=":1104_10_0" dir="L" state="="/>
    <connection from="-1225" to="1221" fromLane="0" toLane="0" via=":1104_11_0" dir="l" state="="/>
    <connection from="-1228" to="803" fromLane="0" toLane="0" via=":785_4_0" dir="r" state="M"/>
    <connection from="-1228" to="-786" fromLane="0" toLane="0" via=":785_5_0" dir="s" state="="/>
    <connection from="-1237" to="-1131" fromLane="0" toLane="0" via=":1130_9_0" dir="r" state="M"/>
    <connection from="-1237" to="1238" fromLane="0" toLane="0" via=":1130_10_0" dir="s" state="="/>
    <connection from="-1237" to="1248" fromLane="0" toLane="0" via=":1130_11_0" dir="l" state="="/>
    <connection from="-1238" to="1248" fromLane="0" toLane="0" via=":1130_3_0" dir="r" state="M"/>
    <connection from="-1238" to="1237" fromLane="0" toLane="0" via=":1130_4_0" dir="s" state="="/>
    <connection from="-1238" to="-1131" fromLane="0" toLane="0" via=":1130_5_0" dir="l" state="="/>
    <connection from="-1248" to="1237" fromLane="0" toLane="0" via=":1130_0_0" dir="r" state="M"/>
    <connection from="-1248" to="-1131" fromLane="0" toLane="0" via=":1130_1_0" dir="s" state="="/>
    <connection from="-1248" to="1238" fromLane="0" toLane="0" via=":1130_2_0" dir="l" state="="/>
    <connection from="-1249" to="-1151" fromLane="0" toLane="0" via=":1150_6_0" dir="r" state="M"/>
    <connection from="-1249" to="-1237" fromLane="0" toLane="0" via=":1150_7_0" dir="R" state="="/>
    <connection from="-1249" to="1253" fromLane="0" toLane="0" via=":1150_8_0" dir="l" state="="/>
    <connection from="-1253" to="1249" fromLane="0" toLane="0" via=":1150_9_0" dir="r" state="M"/>
    <connection from="-1253" to="-1151" fromLane="0" toLane="0" via=":1150_10_0" dir="R" state="="/>
    <connection from="-1253" to="-1237" fromLane="0" toLane="0" via=":1150_11_0" dir="s" state="="/>
    <connection from="-126" to="128" fromLane="0" toLane="0" via=":119_6_0" dir="r" state="M"/>
    <connection from="-126" to="-120" fromLane="0" toLane="0" via=":119_7_0" dir="s" state="="/>
    <connection from="-126" to="142" fromLane="0" toLane="0" via=":119_8_0" dir="l" state="="/>
    <connection from="-1264" to="-547" fromLane="0" toLane="0" via=":546_0_0" dir="R" state="M"/>
    <connection from="-1264" to="-675" fromLane="0" toLane="0" via=":546_1_0" dir="s" state="="/>
    <connection from="-1267" to="-1228" fromLane="0" toLane="0" via=":1220_2_0" dir="r" state="M"/>
    <connection from="-1267" to="-1221" fromLane="0" toLane="0" via=":1220_3_0" dir="l" state="="/>
    <connection from="-1271" to="-1223" fromLane="0" toLane="0" via=":1222_0_0" dir="R" state="M"/>
    <connection from="-1271" to="1277" fromLane="0" toLane="0" via=":1222_1_0" dir="s" state="="/>
    <connection from="-1271" to="1279" fromLane="0" toLane="0" via=":1222_2_0" dir="l" state="="/>
    <connection from="-1277" to="1279" fromLane="0" toLane="0" via=":1222_6_0" dir="r" state="M"/>
    <connection from="-1277" to="1271" fromLane="0" toLane="0" via=":1222_7_0" dir="s" state="="/>
    <connection from="-1277" to="-1223" fromLane="0" toLane="0" via=":1222_8_0" dir="l" state="="/>
    <connection from="-1279" to="1271" fromLane="0" toLane="0" via=":1222_3_0" dir="r" state="M"/>
    <connection from="-1279" to="-1223" fromLane="0" toLane="0" via=":1222_4_0" dir="s" state="="/>
    <connection from="-1279" to="1277" fromLane="0" toLane="0" via=":1222_5_0" dir="l" state="="/>
    <connection from="-128" to="-120" fromLane="0" toLane="0" via=":119_3_0" dir="r" state="M"/>
    <connection from="-128" to="142" fromLane="0" toLane="0" via=":119_4_0" dir="L" state="="/>
    <connection from="-128" to="126" fromLane="0" toLane="0" via=":119_5_0" dir="l" state="="/>
    <connection from="-1281" to="1297" fromLane="0" toLane="0" via=":1224_0_0" dir="r" state="M"/>
    <connection from="-1281" to="1291" fromLane="0" toLane="0" via=":1224_1_0" dir="s" state="="/>
    <connection from="-1281" to="1285" fromLane="0" toLane="0" via=":1224_2_0" dir="L" state="="/>
    <connection from="-1281" to="-1225" fromLane="0" toLane="0" via=":1224_3_0" dir="l" state="="/>
    <connection from="-1285" to="-1225" fromLane="0" toLane="0" via=":1224_8_0" dir="r" state="M"/>
    <connection from="-1285" to="1281" fromLane="0" toLane="0" via=":1224_9_0" dir="R" state="="/>
    <connection from="-1285" to="1297" fromLane="0" toLane="0" via=":1224_10_0" dir="s" state="="/>
    <connection from="-1285" to="1291" fromLane="0" toLane="0" via=":1224_11_0" dir="l" state="="/>
    <connection from="-1291" to="1285" fromLane="0" toLane="0" via=":1224_12_0" dir="r" state="M"/>
    <connection from="-1291" to="-1225" fromLane="0" toLane="0" via=":1224_13_0" dir="R" state="="/>
    <connection from="-1291" to="1281" fromLane="0" toLane="0" via=":1224_14_0" dir="s" state="="/>
    <connection from="-1291" to="1297" fromLane="0" toLane="0" via=":1224_15_0" dir="l" state="="/>
    <connection from="-1297" to="1291" fromLane="0" toLane="0" via=":1224_16_0" dir="r" state="M"/>
    <connection from="-1297" to="1285" fromLane="0" toLane="0" via=":1224_17_0" dir="s" state="="/>
    <connection from="-1297" to="-1225" fromLane="0" toLane="0" via=":1224_18_0" dir="L" state="="/>
    <connection from="-1297" to="1281" fromLane="0" toLane="0" via=":1224_19_0" dir="l" state="="/>
    <connection from="-13" to="3" fromLane="0" toLane="0" via=":1_0_0" dir="r" state="M"/>
    <connection from="-13" to="17" fromLane="0" toLane="0" via=":1_1_0" dir="L" state="="/>
    <connection from="-13" to="7" fromLane="0" toLane="0" via=":1_2_0" dir="l" state="="/>
    <connection from="-1317" to="777" fromLane="0" toLane="0" via=":691_6_0" dir="r" state="M"/>
    <connection from="-1317" to="-692" fromLane="0" toLane="0" via=":691_7_0" dir="s" state="="/>
    <connection from="-1317" to="1335" fromLane="0" toLane="0" via=":691_8_0" dir="l" state="="/>
    <connection from="-1335" to="1317" fromLane="0" toLane="0" via=":691_9_0" dir="r" state="M"/>
    <connection from="-1335" to="777" fromLane="0" toLane="0" via=":691_10_0" dir="s" state="="/>
    <connection from="-1335" to="-692" fromLane="0" toLane="0" via=":691_11_0" dir="l" state="="/>
    <connection from="-1337" to="-1116" fromLane="0" toLane="0" via=":1115_1_0" dir="r" state="M"/>
    <connection from="-1347" to="-1253" fromLane="0" toLane="0" via=":1252_2_0" dir="r" state="M"/>
    <connection from="-1347" to="1351" fromLane="0" toLane="0" via=":1252_3_0" dir="l" state="="/>
    <connection from="-1351" to="1347" fromLane="0" toLane="0" via=":1252_4_0" dir="r" state="M"/>
    <connection from="-1351" to="-1253" fromLane="0" toLane="0" via=":1252_5_0" dir="s" state="="/>
    <connection from="-1354" to="1362" fromLane="0" toLane="0" via=":1263_2_0" dir="r" state="M"/>
    <connection from="-1354" to="-1264" fromLane="0" toLane="0" via=":1263_3_0" dir="s" state="="/>
    <connection from="-1362" to="-1264" fromLane="0" toLane="0" via=":1263_0_0" dir="r" state="M"/>
    <connection from="-1362" to="1354" fromLane="0" toLane="0" via=":1263_1_0" dir="l" state="="/>
    <connection from="-142" to="126" fromLane="0" toLane="0" via=":119_9_0" dir="r" state="M"/>
    <connection from="-142" to="128" fromLane="0" toLane="0" via=":119_10_0" dir="R" state="="/>
    <connection from="-142" to="-120" fromLane="0" toLane="0" via=":119_11_0" dir="l" state="="/>
    <connection from="-149" to="-128" fromLane="0" toLane="0" via=":127_3_0" dir="r" state="M"/>
    <connection from="-149" to="159" fromLane="0" toLane="0" via=":127_4_0" dir="s" state="="/>
    <connection from="-149" to="153" fromLane="0" toLane="0" via=":127_5_0" dir="l" state="="/>
    <connection from="-153" to="149" fromLane="0" toLane="0" via=":127_6_0" dir="r" state="M"/>
    <connection from="-153" to="-128" fromLane="0" toLane="0" via=":127_7_0" dir="s" state="="/>
    <connection from="-153" to="159" fromLane="0" toLane="0" via=":127_8_0" dir="l" state="="/>
    <connection from="-159" to="153" fromLane="0" toLane="0" via=":127_9_0" dir="r" state="M"/>
    <connection from="-159" to="149" fromLane="0" toLane="0" via=":127_10_0" dir="s" state="="/>
    <connection from="-159" to="-128" fromLane="0" toLane="0" via=":127_11_0" dir="l" state="="/>
    <connection from="-160" to="-142" fromLane="0" toLane="0" via=":141_8_0" dir="r" state="M"/>
    <connection from="-160" to="200" fromLane="0" toLane="0" via=":141_9_0" dir="s" state="="/>
    <connection from="-160" to="164" fromLane="0" toLane="0" via=":141_10_0" dir="L" state="="/>
    <connection from="-160" to="170" fromLane="0" toLane="0" via=":141_11_0" dir="l" state="="/>
    <connection from="-164" to="170" fromLane="0" toLane="0" via=":141_16_0" dir="r" state="M"/>
    <connection from="-164" to="160" fromLane="0" toLane="0" via=":141_17_0" dir="R" state="="/>
    <connection from="-164" to="-142" fromLane="0" toLane="0" via=":141_18_0" dir="s" state="="/>
    <connection from="-164" to="200" fromLane="0" toLane="0" via=":141_19_0" dir="l" state="="/>
    <connection from="-17" to="7" fromLane="0" toLane="0" via=":1_6_0" dir="r" state="M"/>
    <connection from="-17" to="13" fromLane="0" toLane="0" via=":1_7_0" dir="R" state="="/>
    <connection from="-17" to="3" fromLane="0" toLane="0" via=":1_8_0" dir="s" state="="/>
    <connection from="-170" to="160" fromLane="0" toLane="0" via=":141_12_0" dir="r" state="M"/>
    <connection from="-170" to="-142" fromLane="0" toLane="0" via=":141_13_0" dir="R" state="="/>
    <connection from="-170" to="200" fromLane="0" toLane="0" via=":141_14_0" dir="L" state="="/>
    <connection from="-170" to="164" fromLane="0" toLane="0" via=":141_15_0" dir="l" state="="/>
    <connection from="-200" to="164" fromLane="0" toLane="0" via=":141_0_0" dir="r" state="M"/>
    <connection from="-200" to="170" fromLane="0" toLane="0" via=":141_1_0" dir="R" state="="/>
    <connection from="-200" to="160" fromLane="0" toLane="0" via=":141_2_0" dir="s" state="="/>
    <connection from="-200" to="-142" fromLane="0" toLane="0" via=":141_3_0" dir="l" state="="/>
    <connection from="-202" to="-7" fromLane="0" toLane="0" via=":6_0_0" dir="r" state="M"/>
    <connection from="-202" to="120" fromLane="0" toLane="0" via=":6_1_0" dir="s" state="="/>
    <connection from="-209" to="224" fromLane="0" toLane="0" via=":2_3_0" dir="r" state="M"/>
    <connection from="-209" to="210" fromLane="0" toLane="0" via=":2_4_0" dir="s" state="="/>
    <connection from="-209" to="-3" fromLane="0" toLane="0" via=":2_5_0" dir="l" state="="/>
    <connection from="-210" to="-3" fromLane="0" toLane="0" via=":2_9_0" dir="r" state="M"/>
    <connection from="-210" to="209" fromLane="0" toLane="0" via=":2_10_0" dir="s" state="="/>
    <connection from="-210" to="224" fromLane="0" toLane="0" via=":2_11_0" dir="l" state="="/>
    <connection from="-224" to="210" fromLane="0" toLane="0" via=":2_0_0" dir="r" state="M"/>
    <connection from="-224" to="-3" fromLane="0" toLane="0" via=":2_1_0" dir="s" state="="/>
    <connection from="-224" to="209" fromLane="0" toLane="0" via=":2_2_0" dir="l" state="="/>
    <connection from="-3" to="17" fromLane="0" toLane="0" via=":1_9_0" dir="R" state="M"/>
    <connection from="-3" to="7" fromLane="0" toLane="0" via=":1_10_0" dir="s" state="="/>
    <connection from="-3" to="13" fromLane="0" toLane="0" via=":1_11_0" dir="l" state="="/>
    <connection from="-327" to="-149" fromLane="0" toLane="0" via=":148_0_0" dir="r" state="M"/>
    <connection from="-327" to="799" fromLane="0" toLane="0" via=":148_1_0" dir="s" state="="/>
    <connection from="-330" to="354" fromLane="0" toLane="0" via=":158_9_0" dir="r" state="M"/>
    <connection from="-330" to="-159" fromLane="0" toLane="0" via=":158_10_0" dir="s" state="="/>
    <connection from="-330" to="-160" fromLane="0" toLane="0" via=":158_11_0" dir="l" state="="/>
    <connection from="-354" to="-159" fromLane="0" toLane="0" via=":158_6_0" dir="r" state="M"/>
    <connection from="-354" to="-160" fromLane="0" toLane="0" via=":158_7_0" dir="s" state="="/>
    <connection from="-354" to="330" fromLane="0" toLane="0" via=":158_8_0" dir="l" state="="/>
    <connection from="-457" to="459" fromLane="0" toLane="0" via=":169_0_0" dir="r" state="M"/>
    <connection from="-457" to="-330" fromLane="0" toLane="0" via=":169_1_0" dir="L" state="="/>
    <connection from="-457" to="-170" fromLane="0" toLane="0" via=":169_2_0" dir="l" state="="/>
    <connection from="-459" to="-330" fromLane="0" toLane="0" via=":169_9_0" dir="s" state="M"/>
    <connection from="-459" to="-170" fromLane="0" toLane="0" via=":169_10_0" dir="L" state="="/>
    <connection from="-459" to="457" fromLane="0" toLane="0" via=":169_11_0" dir="l" state="="/>
    <connection from="-462" to="-202" fromLane="0" toLane="0" via=":201_0_0" dir="s" state="M"/>
    <connection from="-462" to="-327" fromLane="0" toLane="0" via=":201_1_0" dir="l" state="="/>
    <connection from="-471" to="473" fromLane="0" toLane="0" via=":208_4_0" dir="r" state="M"/>
    <connection from="-471" to="485" fromLane="0" toLane="0" via=":208_5_0" dir="R" state="="/>
    <connection from="-471" to="-209" fromLane="0" toLane="0" via=":208_6_0" dir="s" state="="/>
    <connection from="-471" to="547" fromLane="0" toLane="0" via=":208_7_0" dir="l" state="="/>
    <connection from="-473" to="485" fromLane="0" toLane="0" via=":208_0_0" dir="r" state="M"/>
    <connection from="-473" to="-209" fromLane="0" toLane="0" via=":208_1_0" dir="R" state="="/>
    <connection from="-473" to="547" fromLane="0" toLane="0" via=":208_2_0" dir="L" state="="/>
    <connection from="-473" to="471" fromLane="0" toLane="0" via=":208_3_0" dir="l" state="="/>
    <connection from="-485" to="-209" fromLane="0" toLane="0" via=":208_16_0" dir="r" state="M"/>
    <connection from="-485" to="547" fromLane="0" toLane="0" via=":208_17_0" dir="s" state="="/>
    <connection from="-485" to="471" fromLane="0" toLane="0" via=":208_18_0" dir="L" state="="/>
    <connection from="-485" to="473" fromLane="0" toLane="0" via=":208_19_0" dir="l" state="="/>
    <connection from="-547" to="471" fromLane="0" toLane="0" via=":208_8_0" dir="r" state="M"/>
    <connection from="-547" to="473" fromLane="0" toLane="0" via=":208_9_0" dir="R" state="="/>
    <connection from="-547" to="485" fromLane="0" toLane="0" via=":208_10_0" dir="s" state="="/>
    <connection from="-547" to="-209" fromLane="0" toLane="0" via=":208_11_0" dir="l" state="="/>
    <connection from="-651" to="653" fromLane="0" toLane="0" via=":152_9_0" dir="r" state="M"/>
    <connection from="-651" to="655" fromLane="0" toLane="0" via=":152_10_0" dir="s" state="="/>
    <connection from="-651" to="-153" fromLane="0" toLane="0" via=":152_11_0" dir="l" state="="/>
    <connection from="-653" to="655" fromLane="0" toLane="0" via=":152_6_0" dir="r" state="M"/>
    <connection from="-653" to="-153" fromLane="0" toLane="0" via=":152_7_0" dir="s" state="="/>
    <connection from="-653" to="651" fromLane="0" toLane="0" via=":152_8_0" dir="l" state="="/>
    <connection from="-655" to="-153" fromLane="0" toLane="0" via=":152_3_0" dir="r" state="M"/>
    <connection from="-655" to="651" fromLane="0" toLane="0" via=":152_4_0" dir="s" state="="/>
    <connection from="-655" to="653" fromLane="0" toLane="0" via=":152_5_0" dir="l" state="="/>
    <connection from="-667" to="-651" fromLane="0" toLane="0" via=":353_4_0" dir="s" state="M"/>
    <connection from="-667" to="-354" fromLane="0" toLane="0" via=":353_5_0" dir="l" state="="/>
    <connection from="-668" to="-457" fromLane="0" toLane="0" via=":163_9_0" dir="r" state="M"/>
    <connection from="-668" to="-164" fromLane="0" toLane="0" via=":163_10_0" dir="R" state="="/>
    <connection from="-668" to="669" fromLane="0" toLane="0" via=":163_11_0" dir="s" state="="/>
    <connection from="-669" to="668" fromLane="0" toLane="0" via=":163_0_0" dir="s" state="M"/>
    <connection from="-669" to="-457" fromLane="0" toLane="0" via=":163_1_0" dir="L" state="="/>
    <connection from="-669" to="-164" fromLane="0" toLane="0" via=":163_2_0" dir="l" state="="/>
    <connection from="-671" to="-459" fromLane="0" toLane="0" via=":458_4_0" dir="r" state="M"/>
    <connection from="-671" to="-668" fromLane="0" toLane="0" via=":458_5_0" dir="s" state="="/>
    <connection from="-675" to="-13" fromLane="0" toLane="0" via=":12_0_0" dir="l" state="M"/>
    <connection from="-678" to="-471" fromLane="0" toLane="0" via=":470_1_0" dir="r" state="M"/>
    <connection from="-681" to="-485" fromLane="0" toLane="0" via=":484_12_0" dir="r" state="M"/>
    <connection from="-681" to="1217" fromLane="0" toLane="0" via=":484_13_0" dir="s" state="="/>
    <connection from="-681" to="1131" fromLane="0" toLane="0" via=":484_14_0" dir="L" state="="/>
    <connection from="-681" to="1151" fromLane="0" toLane="0" via=":484_15_0" dir="l" state="="/>
    <connection from="-688" to="692" fromLane="0" toLane="0" via=":666_9_0" dir="r" state="M"/>
    <connection from="-688" to="762" fromLane="0" toLane="0" via=":666_10_0" dir="R" state="="/>
    <connection from="-688" to="-667" fromLane="0" toLane="0" via=":666_11_0" dir="s" state="="/>
    <connection from="-692" to="762" fromLane="0" toLane="0" via=":666_6_0" dir="r" state="M"/>
    <connection from="-692" to="-667" fromLane="0" toLane="0" via=":666_7_0" dir="R" state="="/>
    <connection from="-692" to="688" fromLane="0" toLane="0" via=":666_8_0" dir="l" state="="/>
    <connection from="-7" to="13" fromLane="0" toLane="0" via=":1_3_0" dir="r" state="M"/>
    <connection from="-7" to="3" fromLane="0" toLane="0" via=":1_4_0" dir="s" state="="/>
    <connection from="-7" to="17" fromLane="0" toLane="0" via=":1_5_0" dir="l" state="="/>
    <connection from="-762" to="-667" fromLane="0" toLane="0" via=":666_3_0" dir="r" state="M"/>
    <connection from="-762" to="688" fromLane="0" toLane="0" via=":666_4_0" dir="L" state="="/>
    <connection from="-762" to="692" fromLane="0" toLane="0" via=":666_5_0" dir="l" state="="/>
    <connection from="-777" to="-692" fromLane="0" toLane="0" via=":691_3_0" dir="r" state="M"/>
    <connection from="-777" to="1335" fromLane="0" toLane="0" via=":691_4_0" dir="s" state="="/>
    <connection from="-777" to="1317" fromLane="0" toLane="0" via=":691_5_0" dir="l" state="="/>
    <connection from="-786" to="-762" fromLane="0" toLane="0" via=":761_2_0" dir="s" state="M"/>
    <connection from="-786" to="-777" fromLane="0" toLane="0" via=":761_3_0" dir="l" state="="/>
    <connection from="-799" to="327" fromLane="0" toLane="0" via=":148_2_0" dir="s" state="M"/>
    <connection from="-799" to="-149" fromLane="0" toLane="0" via=":148_3_0" dir="l" state="="/>
    <connection from="-803" to="-786" fromLane="0" toLane="0" via=":785_2_0" dir="r" state="M"/>
    <connection from="-803" to="1228" fromLane="0" toLane="0" via=":785_3_0" dir="l" state="="/>
    <connection from="-817" to="819" fromLane="0" toLane="0" via=":798_4_0" dir="r" state="M"/>
    <connection from="-817" to="-799" fromLane="0" toLane="0" via=":798_5_0" dir="l" state="="/>
    <connection from="-819" to="-799" fromLane="0" toLane="0" via=":798_2_0" dir="s" state="M"/>
    <connection from="-819" to="817" fromLane="0" toLane="0" via=":798_3_0" dir="l" state="="/>
    <connection from="-821" to="-655" fromLane="0" toLane="0" via=":654_0_0" dir="r" state="M"/>
    <connection from="-821" to="-973" fromLane="0" toLane="0" via=":654_1_0" dir="s" state="="/>
    <connection from="-821" to="833" fromLane="0" toLane="0" via=":654_2_0" dir="l" state="="/>
    <connection from="-833" to="821" fromLane="0" toLane="0" via=":654_3_0" dir="r" state="M"/>
    <connection from="-833" to="-655" fromLane="0" toLane="0" via=":654_4_0" dir="s" state="="/>
    <connection from="-833" to="-973" fromLane="0" toLane="0" via=":654_5_0" dir="l" state="="/>
    <connection from="-848" to="-817" fromLane="0" toLane="0" via=":816_2_0" dir="r" state="M"/>
    <connection from="-848" to="-821" fromLane="0" toLane="0" via=":816_3_0" dir="l" state="="/>
    <connection from="-952" to="-833" fromLane="0" toLane="0" via=":832_0_0" dir="r" state="M"/>
    <connection from="-952" to="956" fromLane="0" toLane="0" via=":832_1_0" dir="s" state="="/>
    <connection from="-956" to="952" fromLane="0" toLane="0" via=":832_2_0" dir="s" state="M"/>
    <connection from="-956" to="-833" fromLane="0" toLane="0" via=":832_3_0" dir="l" state="="/>
    <connection from="-971" to="-653" fromLane="0" toLane="0" via=":652_3_0" dir="r" state="M"/>
    <connection from="-971" to="-803" fromLane="0" toLane="0" via=":652_4_0" dir="s" state="="/>
    <connection from="-971" to="1090" fromLane="0" toLane="0" via=":652_5_0" dir="l" state="="/>
    <connection from="-973" to="-971" fromLane="0" toLane="0" via=":955_0_0" dir="r" state="M"/>
    <connection from="-973" to="-956" fromLane="0" toLane="0" via=":955_1_0" dir="l" state="="/>
    <connection from="1090" to="-1267" fromLane="0" toLane="0" via=":1089_0_0" dir="r" state="M"/>
    <connection from="1090" to="1105" fromLane="0" toLane="0" via=":1089_1_0" dir="s" state="="/>
    <connection from="1094" to="1110" fromLane="0" toLane="0" via=":1093_0_0" dir="s" state="M"/>
    <connection from="1094" to="1116" fromLane="0" toLane="0" via=":1093_1_0" dir="l" state="="/>
    <connection from="1105" to="1221" fromLane="0" toLane="0" via=":1104_3_0" dir="r" state="M"/>
    <connection from="1105" to="1225" fromLane="0" toLane="0" via=":1104_4_0" dir="s" state="="/>
    <connection from="1105" to="1223" fromLane="0" toLane="0" via=":1104_5_0" dir="l" state="="/>
    <connection from="1116" to="1337" fromLane="0" toLane="0" via=":1115_0_0" dir="l" state="M"/>
    <connection from="1131" to="1238" fromLane="0" toLane="0" via=":1130_6_0" dir="r" state="M"/>
    <connection from="1131" to="1248" fromLane="0" toLane="0" via=":1130_7_0" dir="s" state="="/>
    <connection from="1131" to="1237" fromLane="0" toLane="0" via=":1130_8_0" dir="l" state="="/>
    <connection from="1151" to="-1237" fromLane="0" toLane="0" via=":1150_3_0" dir="r" state="M"/>
    <connection from="1151" to="1253" fromLane="0" toLane="0" via=":1150_4_0" dir="s" state="="/>
    <connection from="1151" to="1249" fromLane="0" toLane="0" via=":1150_5_0" dir="l" state="="/>
    <connection from="120" to="142" fromLane="0" toLane="0" via=":119_0_0" dir="r" state="M"/>
    <connection from="120" to="126" fromLane="0" toLane="0" via=":119_1_0" dir="s" state="="/>
    <connection from="120" to="128" fromLane="0" toLane="0" via=":119_2_0" dir="l" state="="/>
    <connection from="1217" to="-1238" fromLane="0" toLane="0" via=":1216_0_0" dir="l" state="M"/>
    <connection from="1221" to="1267" fromLane="0" toLane="0" via=":1220_4_0" dir="r" state="M"/>
    <connection from="1221" to="-1228" fromLane="0" toLane="0" via=":1220_5_0" dir="s" state="="/>
    <connection from="1223" to="1277" fromLane="0" toLane="0" via=":1222_9_0" dir="r" state="M"/>
    <connection from="1223" to="1279" fromLane="0" toLane="0" via=":1222_10_0" dir="s" state="="/>
    <connection from="1223" to="1271" fromLane="0" toLane="0" via=":1222_11_0" dir="L" state="="/>
    <connection from="1225" to="1281" fromLane="0" toLane="0" via=":1224_4_0" dir="r" state="M"/>
    <connection from="1225" to="1297" fromLane="0" toLane="0" via=":1224_5_0" dir="R" state="="/>
    <connection from="1225" to="1291" fromLane="0" toLane="0" via=":1224_6_0" dir="s" state="="/>
    <connection from="1225" to="1285" fromLane="0" toLane="0" via=":1224_7_0" dir="l" state="="/>
    <connection from="1228" to="-1221" fromLane="0" toLane="0" via=":1220_0_0" dir="s" state="M"/>
    <connection from="1228" to="1267" fromLane="0" toLane="0" via=":1220_1_0" dir="l" state="="/>
    <connection from="1237" to="1253" fromLane="0" toLane="0" via=":1150_0_0" dir="s" state="M"/>
    <connection from="1237" to="1249" fromLane="0" toLane="0" via=":1150_1_0" dir="L" state="="/>
    <connection from="1237" to="-1151" fromLane="0" toLane="0" via=":1150_2_0" dir="l" state="="/>
    <connection from="1238" to="-1217" fromLane="0" toLane="0" via=":1216_1_0" dir="r" state="M"/>
    <connection from="1249" to="-224" fromLane="0" toLane="0" via=":223_0_0" dir="s" state="M"/>
    <connection from="1249" to="-681" fromLane="0" toLane="0" via=":223_1_0" dir="l" state="="/>
    <connection from="1253" to="1351" fromLane="0" toLane="0" via=":1252_0_0" dir="s" state="M"/>
    <connection from="1253" to="1347" fromLane="0" toLane="0" via=":1252_1_0" dir="l" state="="/>
    <connection from="1264" to="1354" fromLane="0" toLane="0" via=":1263_4_0" dir="s" state="M"/>
    <connection from="1264" to="1362" fromLane="0" toLane="0" via=":1263_5_0" dir="l" state="="/>
    <connection from="1267" to="1105" fromLane="0" toLane="0" via=":1089_4_0" dir="r" state="M"/>
    <connection from="1267" to="-1090" fromLane="0" toLane="0" via=":1089_5_0" dir="l" state="="/>
    <connection from="128" to="159" fromLane="0" toLane="0" via=":127_0_0" dir="r" state="M"/>
    <connection from="128" to="153" fromLane="0" toLane="0" via=":127_1_0" dir="s" state="="/>
    <connection from="128" to="149" fromLane="0" toLane="0" via=":127_2_0" dir="l" state="="/>
    <connection from="13" to="675" fromLane="0" toLane="0" via=":12_1_0" dir="r" state="M"/>
    <connection from="1335" to="-1337" fromLane="0" toLane="0" via=":1334_0_0" dir="s" state="M"/>
    <connection from="1337" to="-1335" fromLane="0" toLane="0" via=":1334_1_0" dir="s" state="M"/>
    <connection from="142" to="200" fromLane="0" toLane="0" via=":141_4_0" dir="r" state="M"/>
    <connection from="142" to="164" fromLane="0" toLane="0" via=":141_5_0" dir="s" state="="/>
    <connection from="142" to="170" fromLane="0" toLane="0" via=":141_6_0" dir="L" state="="/>
    <connection from="142" to="160" fromLane="0" toLane="0" via=":141_7_0" dir="l" state="="/>
    <connection from="149" to="799" fromLane="0" toLane="0" via=":148_4_0" dir="r" state="M"/>
    <connection from="149" to="327" fromLane="0" toLane="0" via=":148_5_0" dir="l" state="="/>
    <connection from="153" to="651" fromLane="0" toLane="0" via=":152_0_0" dir="r" state="M"/>
    <connection from="153" to="653" fromLane="0" toLane="0" via=":152_1_0" dir="s" state="="/>
    <connection from="153" to="655" fromLane="0" toLane="0" via=":152_2_0" dir="l" state="="/>
    <connection from="159" to="-160" fromLane="0" toLane="0" via=":158_3_0" dir="r" state="M"/>
    <connection from="159" to="330" fromLane="0" toLane="0" via=":158_4_0" dir="s" state="="/>
    <connection from="159" to="354" fromLane="0" toLane="0" via=":158_5_0" dir="l" state="="/>
    <connection from="160" to="330" fromLane="0" toLane="0" via=":158_0_0" dir="r" state="M"/>
    <connection from="160" to="354" fromLane="0" toLane="0" via=":158_1_0" dir="s" state="="/>
    <connection from="160" to="-159" fromLane="0" toLane="0" via=":158_2_0" dir="l" state="="/>
    <connection from="164" to="669" fromLane="0" toLane="0" via=":163_3_0" dir="r" state="M"/>
    <connection from="164" to="668" fromLane="0" toLane="0" via=":163_4_0" dir="L" state="="/>
    <connection from="164" to="-457" fromLane="0" toLane="0" via=":163_5_0" dir="l" state="="/>
    <connection from="170" to="457" fromLane="0" toLane="0" via=":169_3_0" dir="r" state="M"/>
    <connection from="170" to="459" fromLane="0" toLane="0" via=":169_4_0" dir="R" state="="/>
    <connection from="170" to="-330" fromLane="0" toLane="0" via=":169_5_0" dir="l" state="="/>
    <connection from="200" to="-210" fromLane="0" toLane="0" via=":199_2_0" dir="r" state="M"/>
    <connection from="200" to="-669" fromLane="0" toLane="0" via=":199_3_0" dir="l" state="="/>
    <connection from="202" to="-327" fromLane="0" toLane="0" via=":201_4_0" dir="r" state="M"/>
    <connection from="202" to="462" fromLane="0" toLane="0" via=":201_5_0" dir="s" state="="/>
    <connection from="209" to="547" fromLane="0" toLane="0" via=":208_12_0" dir="r" state="M"/>
    <connection from="209" to="471" fromLane="0" toLane="0" via=":208_13_0" dir="s" state="="/>
    <connection from="209" to="473" fromLane="0" toLane="0" via=":208_14_0" dir="L" state="="/>
    <connection from="209" to="485" fromLane="0" toLane="0" via=":208_15_0" dir="l" state="="/>
    <connection from="210" to="-669" fromLane="0" toLane="0" via=":199_0_0" dir="s" state="M"/>
    <connection from="210" to="-200" fromLane="0" toLane="0" via=":199_1_0" dir="l" state="="/>
    <connection from="224" to="-681" fromLane="0" toLane="0" via=":223_4_0" dir="r" state="M"/>
    <connection from="224" to="-1249" fromLane="0" toLane="0" via=":223_5_0" dir="s" state="="/>
    <connection from="3" to="209" fromLane="0" toLane="0" via=":2_6_0" dir="r" state="M"/>
    <connection from="3" to="224" fromLane="0" toLane="0" via=":2_7_0" dir="s" state="="/>
    <connection from="3" to="210" fromLane="0" toLane="0" via=":2_8_0" dir="l" state="="/>
    <connection from="327" to="462" fromLane="0" toLane="0" via=":201_2_0" dir="r" state="M"/>
    <connection from="327" to="-202" fromLane="0" toLane="0" via=":201_3_0" dir="l" state="="/>
    <connection from="330" to="-170" fromLane="0" toLane="0" via=":169_6_0" dir="r" state="M"/>
    <connection from="330" to="457" fromLane="0" toLane="0" via=":169_7_0" dir="R" state="="/>
    <connection from="330" to="459" fromLane="0" toLane="0" via=":169_8_0" dir="s" state="="/>
    <connection from="354" to="667" fromLane="0" toLane="0" via=":353_0_0" dir="r" state="M"/>
    <connection from="354" to="-651" fromLane="0" toLane="0" via=":353_1_0" dir="l" state="="/>
    <connection from="457" to="-164" fromLane="0" toLane="0" via=":163_6_0" dir="r" state="M"/>
    <connection from="457" to="669" fromLane="0" toLane="0" via=":163_7_0" dir="R" state="="/>
    <connection from="457" to="668" fromLane="0" toLane="0" via=":163_8_0" dir="l" state="="/>
    <connection from="459" to="-668" fromLane="0" toLane="0" via=":458_2_0" dir="r" state="M"/>
    <connection from="459" to="671" fromLane="0" toLane="0" via=":458_3_0" dir="l" state="="/>
    <connection from="471" to="678" fromLane="0" toLane="0" via=":470_0_0" dir="l" state="M"/>
    <connection from="473" to="-678" fromLane="0" toLane="0" via=":472_4_0" dir="r" state="M"/>
    <connection from="473" to="1123" fromLane="0" toLane="0" via=":472_5_0" dir="s" state="="/>
    <connection from="485" to="1217" fromLane="0" toLane="0" via=":484_8_0" dir="r" state="M"/>
    <connection from="485" to="1131" fromLane="0" toLane="0" via=":484_9_0" dir="s" state="="/>
    <connection from="485" to="1151" fromLane="0" toLane="0" via=":484_10_0" dir="L" state="="/>
    <connection from="485" to="681" fromLane="0" toLane="0" via=":484_11_0" dir="l" state="="/>
    <connection from="547" to="-675" fromLane="0" toLane="0" via=":546_4_0" dir="r" state="M"/>
    <connection from="547" to="1264" fromLane="0" toLane="0" via=":546_5_0" dir="s" state="="/>
    <connection from="651" to="-354" fromLane="0" toLane="0" via=":353_2_0" dir="r" state="M"/>
    <connection from="651" to="667" fromLane="0" toLane="0" via=":353_3_0" dir="s" state="="/>
    <connection from="653" to="-803" fromLane="0" toLane="0" via=":652_0_0" dir="r" state="M"/>
    <connection from="653" to="1090" fromLane="0" toLane="0" via=":652_1_0" dir="s" state="="/>
    <connection from="653" to="971" fromLane="0" toLane="0" via=":652_2_0" dir="l" state="="/>
    <connection from="655" to="-973" fromLane="0" toLane="0" via=":654_9_0" dir="r" state="M"/>
    <connection from="655" to="833" fromLane="0" toLane="0" via=":654_10_0" dir="s" state="="/>
    <connection from="655" to="821" fromLane="0" toLane="0" via=":654_11_0" dir="l" state="="/>
    <connection from="667" to="688" fromLane="0" toLane="0" via=":666_0_0" dir="s" state="M"/>
    <connection from="667" to="692" fromLane="0" toLane="0" via=":666_1_0" dir="L" state="="/>
    <connection from="667" to="762" fromLane="0" toLane="0" via=":666_2_0" dir="l" state="="/>
    <connection from="668" to="671" fromLane="0" toLane="0" via=":458_0_0" dir="s" state="M"/>
    <connection from="668" to="-459" fromLane="0" toLane="0" via=":458_1_0" dir="l" state="="/>
    <connection from="669" to="-200" fromLane="0" toLane="0" via=":199_4_0" dir="r" state="M"/>
    <connection from="669" to="-210" fromLane="0" toLane="0" via=":199_5_0" dir="s" state="="/>
    <connection from="671" to="1094" fromLane="0" toLane="0" via=":670_0_0" dir="r" state="M"/>
    <connection from="671" to="-688" fromLane="0" toLane="0" via=":670_1_0" dir="l" state="="/>
    <connection from="675" to="1264" fromLane="0" toLane="0" via=":546_2_0" dir="s" state="M"/>
    <connection from="675" to="-547" fromLane="0" toLane="0" via=":546_3_0" dir="l" state="="/>
    <connection from="678" to="1123" fromLane="0" toLane="0" via=":472_2_0" dir="r" state="M"/>
    <connection from="678" to="-473" fromLane="0" toLane="0" via=":472_3_0" dir="l" state="="/>
    <connection from="681" to="-1249" fromLane="0" toLane="0" via=":223_2_0" dir="r" state="M"/>
    <connection from="681" to="-224" fromLane="0" toLane="0" via=":223_3_0" dir="l" state="="/>
    <connection from="688" to="-671" fromLane="0" toLane="0" via=":670_2_0" dir="r" state="M"/>
    <connection from="688" to="1094" fromLane="0" toLane="0" via=":670_3_0" dir="s" state="="/>
    <connection from="692" to="1335" fromLane="0" toLane="0" via=":691_0_0" dir="r" state="M"/>
    <connection from="692" to="1317" fromLane="0" toLane="0" via=":691_1_0" dir="s" state="="/>
    <connection from="692" to="777" fromLane="0" toLane="0" via=":691_2_0" dir="l" state="="/>
    <connection from="7" to="120" fromLane="0" toLane="0" via=":6_4_0" dir="r" state="M"/>
    <connection from="7" to="202" fromLane="0" toLane="0" via=":6_5_0" dir="l" state="="/>
    <connection from="762" to="-777" fromLane="0" toLane="0" via=":761_0_0" dir="r" state="M"/>
    <connection from="762" to="786" fromLane="0" toLane="0" via=":761_1_0" dir="s" state="="/>
    <connection from="777" to="786" fromLane="0" toLane="0" via=":761_4_0" dir="r" state="M"/>
    <connection from="777" to="-762" fromLane="0" toLane="0" via=":761_5_0" dir="l" state="="/>
    <connection from="786" to="1228" fromLane="0" toLane="0" via=":785_0_0" dir="s" state="M"/>
    <connection from="786" to="803" fromLane="0" toLane="0" via=":785_1_0" dir="l" state="="/>
    <connection from="799" to="817" fromLane="0" toLane="0" via=":798_0_0" dir="r" state="M"/>
    <connection from="799" to="819" fromLane="0" toLane="0" via=":798_1_0" dir="s" state="="/>
    <connection from="803" to="1090" fromLane="0" toLane="0" via=":652_9_0" dir="r" state="M"/>
    <connection from="803" to="971" fromLane="0" toLane="0" via=":652_10_0" dir="s" state="="/>
    <connection from="803" to="-653" fromLane="0" toLane="0" via=":652_11_0" dir="l" state="="/>
    <connection from="817" to="-821" fromLane="0" toLane="0" via=":816_0_0" dir="s" state="M"/>
    <connection from="817" to="848" fromLane="0" toLane="0" via=":816_1_0" dir="l" state="="/>
    <connection from="819" to="-848" fromLane="0" toLane="0" via=":818_0_0" dir="r" state="M"/>
    <connection from="819" to="-952" fromLane="0" toLane="0" via=":818_1_0" dir="R" state="="/>
    <connection from="821" to="848" fromLane="0" toLane="0" via=":816_4_0" dir="r" state="M"/>
    <connection from="821" to="-817" fromLane="0" toLane="0" via=":816_5_0" dir="s" state="="/>
    <connection from="833" to="956" fromLane="0" toLane="0" via=":832_4_0" dir="r" state="M"/>
    <connection from="833" to="952" fromLane="0" toLane="0" via=":832_5_0" dir="l" state="="/>
    <connection from="848" to="-952" fromLane="0" toLane="0" via=":818_4_0" dir="r" state="M"/>
    <connection from="848" to="-819" fromLane="0" toLane="0" via=":818_5_0" dir="l" state="="/>
    <connection from="952" to="-819" fromLane="0" toLane="0" via=":818_2_0" dir="L" state="M"/>
    <connection from="952" to="-848" fromLane="0" toLane="0" via=":818_3_0" dir="l" state="="/>
    <connection from="956" to="973" fromLane="0" toLane="0" via=":955_2_0" dir="r" state="M"/>
    <connection from="956" to="-971" fromLane="0" toLane="0" via=":955_3_0" dir="R" state="="/>
    <connection from="971" to="-956" fromLane="0" toLane="0" via=":955_4_0" dir="L" state="M"/>
    <connection from="971" to="973" fromLane="0" toLane="0" via=":955_5_0" dir="l" state="="/>
    <connection from="973" to="833" fromLane="0" toLane="0" via=":654_6_0" dir="r" state="M"/>
    <connection from="973" to="821" fromLane="0" toLane="0" via=":654_7_0" dir="s" state="="/>
    <connection from="973" to="-655" fromLane="0" toLane="0" via=":654_8_0" dir="l" state="="/>

    <connection from=":1_0" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="17" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1_2" to="7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_6" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="13" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_9" to="17" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1_10" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_11" to="13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1089_0" to="-1267" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1089_1" to="1105" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1089_2" to="-1090" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1089_3" to="-1267" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1089_4" to="1105" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1089_5" to="-1090" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1093_0" to="1110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1093_1" to="1116" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1093_2" to="-1094" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1093_3" to="1110" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1093_4" to="1116" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1093_5" to="-1094" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1104_0" to="1225" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1104_1" to="1223" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1104_2" to="-1105" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1104_3" to="1221" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1104_4" to="1225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1104_5" to="1223" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1104_6" to="-1105" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1104_7" to="1221" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1104_8" to="1225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1104_9" to="1223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1104_10" to="-1105" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1104_11" to="1221" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1115_0" to="1337" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1115_1" to="-1116" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1130_0" to="1237" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1130_1" to="-1131" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130_2" to="1238" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1130_3" to="1248" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1130_4" to="1237" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130_5" to="-1131" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1130_6" to="1238" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1130_7" to="1248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130_8" to="1237" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1130_9" to="-1131" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1130_10" to="1238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130_11" to="1248" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1150_0" to="1253" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150_1" to="1249" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1150_2" to="-1151" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1150_3" to="-1237" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1150_4" to="1253" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150_5" to="1249" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1150_6" to="-1151" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1150_7" to="-1237" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1150_8" to="1253" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1150_9" to="1249" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1150_10" to="-1151" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1150_11" to="-1237" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_0" to="142" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_1" to="126" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_2" to="128" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_3" to="-120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_4" to="142" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":119_5" to="126" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_6" to="128" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_7" to="-120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_8" to="142" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_9" to="126" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_10" to="128" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":119_11" to="-120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_0" to="-13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_1" to="675" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1216_0" to="-1238" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1216_1" to="-1217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1220_0" to="-1221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220_1" to="1267" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1220_2" to="-1228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1220_3" to="-1221" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1220_4" to="1267" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1220_5" to="-1228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1222_0" to="-1223" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1222_1" to="1277" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1222_2" to="1279" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1222_3" to="1271" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1222_4" to="-1223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1222_5" to="1277" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1222_6" to="1279" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1222_7" to="1271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1222_8" to="-1223" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1222_9" to="1277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1222_10" to="1279" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1222_11" to="1271" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1224_0" to="1297" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1224_1" to="1291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_2" to="1285" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1224_3" to="-1225" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1224_4" to="1281" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1224_5" to="1297" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1224_6" to="1291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_7" to="1285" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1224_8" to="-1225" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1224_9" to="1281" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1224_10" to="1297" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_11" to="1291" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1224_12" to="1285" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1224_13" to="-1225" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1224_14" to="1281" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_15" to="1297" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1224_16" to="1291" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1224_17" to="1285" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1224_18" to="-1225" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1224_19" to="1281" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1252_0" to="1351" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1252_1" to="1347" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1252_2" to="-1253" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1252_3" to="1351" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1252_4" to="1347" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1252_5" to="-1253" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1263_0" to="-1264" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1263_1" to="1354" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1263_2" to="1362" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1263_3" to="-1264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1263_4" to="1354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1263_5" to="1362" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_0" to="159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_1" to="153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_2" to="149" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_3" to="-128" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_4" to="159" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_5" to="153" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_6" to="149" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_7" to="-128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_8" to="159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_9" to="153" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_10" to="149" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_11" to="-128" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1334_0" to="-1337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1334_1" to="-1335" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_0" to="164" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":141_1" to="170" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":141_2" to="160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_3" to="-142" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":141_4" to="200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":141_5" to="164" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_6" to="170" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":141_7" to="160" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":141_8" to="-142" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":141_9" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_10" to="164" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":141_11" to="170" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":141_12" to="160" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":141_13" to="-142" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":141_14" to="200" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":141_15" to="164" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":141_16" to="170" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":141_17" to="160" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":141_18" to="-142" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_19" to="200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":148_0" to="-149" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":148_1" to="799" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_2" to="327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_3" to="-149" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":148_4" to="799" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":148_5" to="327" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_0" to="651" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_1" to="653" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_2" to="655" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_3" to="-153" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_4" to="651" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_5" to="653" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_6" to="655" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_7" to="-153" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_8" to="651" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_9" to="653" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_10" to="655" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_11" to="-153" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":158_0" to="330" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":158_1" to="354" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":158_2" to="-159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":158_3" to="-160" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":158_4" to="330" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":158_5" to="354" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":158_6" to="-159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":158_7" to="-160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":158_8" to="330" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":158_9" to="354" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":158_10" to="-159" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":158_11" to="-160" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":163_0" to="668" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":163_1" to="-457" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":163_2" to="-164" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":163_3" to="669" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":163_4" to="668" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":163_5" to="-457" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":163_6" to="-164" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":163_7" to="669" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":163_8" to="668" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":163_9" to="-457" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":163_10" to="-164" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":163_11" to="669" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":169_0" to="459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":169_1" to="-330" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":169_2" to="-170" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":169_3" to="457" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":169_4" to="459" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":169_5" to="-330" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":169_6" to="-170" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":169_7" to="457" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":169_8" to="459" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":169_9" to="-330" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":169_10" to="-170" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":169_11" to="457" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":199_0" to="-669" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_1" to="-200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":199_2" to="-210" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_3" to="-669" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":199_4" to="-200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_5" to="-210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_0" to="210" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_3" to="224" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_4" to="210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_6" to="209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_7" to="224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_8" to="210" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_9" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_10" to="209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_11" to="224" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":201_0" to="-202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":201_1" to="-327" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":201_2" to="462" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":201_3" to="-202" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":201_4" to="-327" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":201_5" to="462" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":208_0" to="485" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":208_1" to="-209" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":208_2" to="547" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":208_3" to="471" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":208_4" to="473" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":208_5" to="485" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":208_6" to="-209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":208_7" to="547" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":208_8" to="471" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":208_9" to="473" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":208_10" to="485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":208_11" to="-209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":208_12" to="547" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":208_13" to="471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":208_14" to="473" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":208_15" to="485" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":208_16" to="-209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":208_17" to="547" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":208_18" to="471" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":208_19" to="473" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":223_0" to="-224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":223_1" to="-681" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":223_2" to="-1249" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":223_3" to="-224" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":223_4" to="-681" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":223_5" to="-1249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_0" to="667" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":353_1" to="-651" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":353_2" to="-354" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":353_3" to="667" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_4" to="-651" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":353_5" to="-354" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":458_0" to="671" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":458_1" to="-459" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":458_2" to="-668" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":458_3" to="671" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":458_4" to="-459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":458_5" to="-668" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":470_0" to="678" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":470_1" to="-471" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":472_0" to="-473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_1" to="-678" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":472_2" to="1123" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":472_3" to="-473" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":472_4" to="-678" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":472_5" to="1123" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":484_0" to="1151" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":484_1" to="681" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":484_2" to="-485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":484_3" to="1217" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":484_4" to="1131" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":484_5" to="1151" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":484_6" to="681" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":484_7" to="-485" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":484_8" to="1217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":484_9" to="1131" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":484_10" to="1151" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":484_11" to="681" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":484_12" to="-485" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":484_13" to="1217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":484_14" to="1131" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":484_15" to="1151" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":484_16" to="681" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":484_17" to="-485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":484_18" to="1217" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":484_19" to="1131" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":546_0" to="-547" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":546_1" to="-675" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":546_2" to="1264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":546_3" to="-547" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":546_4" to="-675" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":546_5" to="1264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_0" to="-7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_2" to="202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_3" to="-7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_4" to="120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_5" to="202" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":652_0" to="-803" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":652_1" to="1090" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":652_2" to="971" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":652_3" to="-653" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":652_4" to="-803" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":652_5" to="1090" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":652_6" to="971" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":652_7" to="-653" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":652_8" to="-803" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":652_9" to="1090" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":652_10" to="971" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":652_11" to="-653" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":654_0" to="-655" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":654_1" to="-973" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":654_2" to="833" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":654_3" to="821" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":654_4" to="-655" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":654_5" to="-973" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":654_6" to="833" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":654_7" to="821" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":654_8" to="-655" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":654_9" to="-973" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":654_10" to="833" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":654_11" to="821" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":666_0" to="688" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":666_1" to="692" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":666_2" to="762" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":666_3" to="-667" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":666_4" to="688" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":666_5" to="692" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":666_6" to="762" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":666_7" to="-667" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":666_8" to="688" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":666_9" to="692" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":666_10" to="762" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":666_11" to="-667" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":670_0" to="1094" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":670_1" to="-688" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":670_2" to="-671" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":670_3" to="1094" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":670_4" to="-688" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":670_5" to="-671" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":691_0" to="1335" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":691_1" to="1317" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":691_2" to="777" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":691_3" to="-692" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":691_4" to="1335" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":691_5" to="1317" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":691_6" to="777" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":691_7" to="-692" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":691_8" to="1335" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":691_9" to="1317" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":691_10" to="777" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":691_11" to="-692" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":761_0" to="-777" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":761_1" to="786" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":761_2" to="-762" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":761_3" to="-777" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":761_4" to="786" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":761_5" to="-762" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":785_0" to="1228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":785_1" to="803" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":785_2" to="-786" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":785_3" to="1228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":785_4" to="803" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":785_5" to="-786" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":798_0" to="817" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":798_1" to="819" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":798_2" to="-799" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":798_3" to="817" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":798_4" to="819" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":798_5" to="-799" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":816_0" to="-821" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":816_1" to="848" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":816_2" to="-817" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":816_3" to="-821" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":816_4" to="848" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":816_5" to="-817" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":818_0" to="-848" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":818_1" to="-952" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":818_2" to="-819" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":818_3" to="-848" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":818_4" to="-952" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":818_5" to="-819" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":832_0" to="-833" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":832_1" to="956" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":832_2" to="952" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":832_3" to="-833" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":832_4" to="956" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":832_5" to="952" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":955_0" to="-971" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":955_1" to="-956" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":955_2" to="973" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":955_3" to="-971" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":955_4" to="-956" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":955_5" to="973" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
