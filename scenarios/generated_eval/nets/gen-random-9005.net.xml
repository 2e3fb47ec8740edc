<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="988.68,1334.12" convBoundary="0.00,0.00,2242.60,1981.42" origBoundary="-988.68,-1334.12,1253.92,647.30" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="16.00" length="19.37" width="3.30" shape="997.85,1340.37 993.69,1338.82 988.58,1337.57 983.37,1336.81 978.96,1336.77"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="16.00" length="21.21" width="3.30" shape="997.85,1340.37 993.79,1337.97 989.03,1334.49 984.54,1330.68 981.30,1327.26"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="7.47" length="18.59" width="3.30" shape="997.85,1340.37 992.97,1337.25 991.35,1334.14 993.01,1331.06 997.94,1328.00"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="5.57" length="9.62" width="3.30" shape="999.33,1331.00 996.78,1332.58 995.92,1334.17 996.75,1335.78 999.28,1337.40"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="16.00" length="21.22" width="3.30" shape="999.33,1331.00 994.93,1332.72 989.31,1334.48 983.60,1335.95 978.96,1336.77"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="10.32" length="6.80" width="3.30" shape="999.33,1331.00 994.02,1332.71 992.79,1332.69"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="10.32" length="13.31" width="3.30" shape="992.79,1332.69 989.24,1332.65 985.00,1330.84 981.30,1327.26"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="9.15" length="15.61" width="3.30" shape="983.91,1325.25 986.76,1327.98 990.05,1329.35 993.78,1329.36 997.94,1328.00"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="16.00" length="19.70" width="3.30" shape="983.91,1325.25 986.97,1328.51 991.05,1331.99 995.41,1335.14 999.28,1337.40"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="7.47" length="17.40" width="3.30" shape="983.91,1325.25 986.56,1329.80 986.61,1333.23 984.08,1335.56 978.96,1336.77"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="5.68" length="9.40" width="3.30" shape="978.62,1333.49 981.39,1332.83 982.76,1331.58 982.73,1329.72 981.30,1327.26"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="16.00" length="20.13" width="3.30" shape="978.62,1333.49 983.10,1332.71 988.45,1331.34 993.71,1329.68 997.94,1328.00"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="16.00" length="3.92" width="3.30" shape="978.62,1333.49 982.55,1333.56"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="16.00" length="17.24" width="3.30" shape="982.55,1333.56 983.32,1333.58 989.13,1334.44 994.85,1335.80 999.28,1337.40"/>
    </edge>
    <edge id=":104_0" function="internal">
        <lane id=":104_0_0" index="0" speed="16.00" length="12.51" width="3.30" shape="1463.11,1520.20 1460.05,1521.62 1457.53,1523.06 1455.27,1524.85 1452.97,1527.28"/>
    </edge>
    <edge id=":104_1" function="internal">
        <lane id=":104_1_0" index="0" speed="7.93" length="3.99" width="3.30" shape="1463.11,1520.20 1459.27,1521.27"/>
    </edge>
    <edge id=":104_6" function="internal">
        <lane id=":104_6_0" index="0" speed="7.93" length="10.80" width="3.30" shape="1459.27,1521.27 1459.16,1521.30 1455.90,1520.81 1453.35,1518.73 1451.49,1515.07"/>
    </edge>
    <edge id=":104_2" function="internal">
        <lane id=":104_2_0" index="0" speed="6.36" length="9.13" width="3.30" shape="1454.62,1514.01 1455.76,1516.27 1457.34,1517.55 1459.35,1517.86 1461.79,1517.18"/>
    </edge>
    <edge id=":104_3" function="internal">
        <lane id=":104_3_0" index="0" speed="10.25" length="14.00" width="3.30" shape="1454.62,1514.01 1455.54,1517.87 1455.57,1521.37 1454.71,1524.51 1452.97,1527.28"/>
    </edge>
    <edge id=":104_4" function="internal">
        <lane id=":104_4_0" index="0" speed="8.98" length="10.60" width="3.30" shape="1450.45,1525.16 1451.71,1523.11 1452.30,1520.75 1452.23,1518.07 1451.49,1515.07"/>
    </edge>
    <edge id=":104_5" function="internal">
        <lane id=":104_5_0" index="0" speed="16.00" length="13.99" width="3.30" shape="1450.45,1525.16 1452.94,1522.58 1455.61,1520.49 1458.54,1518.74 1461.79,1517.18"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" speed="9.53" length="14.53" width="3.30" shape="649.06,1390.65 646.06,1391.89 643.70,1394.12 641.96,1397.35 640.86,1401.58"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" speed="16.00" length="18.03" width="3.30" shape="649.06,1390.65 645.01,1391.81 640.52,1393.48 636.12,1395.38 632.33,1397.26"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" speed="7.81" length="15.14" width="3.30" shape="649.06,1390.65 644.82,1390.97 641.72,1389.79 639.76,1387.11 638.94,1382.94"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" speed="6.21" length="9.14" width="3.30" shape="642.24,1382.77 642.73,1385.30 643.91,1386.91 645.79,1387.62 648.35,1387.43"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" speed="16.00" length="18.88" width="3.30" shape="642.24,1382.77 642.24,1387.13 641.95,1392.20 641.46,1397.26 640.86,1401.58"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" speed="10.94" length="4.87" width="3.30" shape="642.24,1382.77 641.51,1386.54 641.02,1387.46"/>
    </edge>
    <edge id=":11_12" function="internal">
        <lane id=":11_12_0" index="0" speed="10.94" length="13.29" width="3.30" shape="641.02,1387.46 639.30,1390.66 636.09,1394.46 632.33,1397.26"/>
    </edge>
    <edge id=":11_6" function="internal">
        <lane id=":11_6_0" index="0" speed="9.92" length="14.82" width="3.30" shape="630.77,1394.35 634.48,1391.93 637.07,1389.22 638.56,1386.22 638.94,1382.94"/>
    </edge>
    <edge id=":11_7" function="internal">
        <lane id=":11_7_0" index="0" speed="16.00" length="18.92" width="3.30" shape="630.77,1394.35 634.69,1392.42 639.38,1390.41 644.16,1388.64 648.35,1387.43"/>
    </edge>
    <edge id=":11_8" function="internal">
        <lane id=":11_8_0" index="0" speed="7.46" length="18.27" width="3.30" shape="630.77,1394.35 636.05,1392.31 639.49,1392.84 641.10,1395.93 640.86,1401.58"/>
    </edge>
    <edge id=":11_9" function="internal">
        <lane id=":11_9_0" index="0" speed="5.59" length="9.56" width="3.30" shape="637.61,1401.04 637.73,1398.08 636.89,1396.47 635.09,1396.19 632.33,1397.26"/>
    </edge>
    <edge id=":11_10" function="internal">
        <lane id=":11_10_0" index="0" speed="16.00" length="18.17" width="3.30" shape="637.61,1401.04 638.20,1396.83 638.68,1392.01 638.95,1387.18 638.94,1382.94"/>
    </edge>
    <edge id=":11_11" function="internal">
        <lane id=":11_11_0" index="0" speed="10.56" length="5.45" width="3.30" shape="637.61,1401.04 639.07,1396.65 639.50,1395.95"/>
    </edge>
    <edge id=":11_13" function="internal">
        <lane id=":11_13_0" index="0" speed="10.56" length="12.57" width="3.30" shape="639.50,1395.95 641.68,1392.46 644.95,1389.17 648.35,1387.43"/>
    </edge>
    <edge id=":117_0" function="internal">
        <lane id=":117_0_0" index="0" speed="6.55" length="14.44" width="3.30" shape="817.43,1824.09 813.35,1826.19 810.71,1826.05 809.53,1823.70 809.81,1819.12"/>
    </edge>
    <edge id=":117_1" function="internal">
        <lane id=":117_1_0" index="0" speed="4.16" length="4.81" width="3.30" shape="813.06,1819.69 812.97,1821.22 813.36,1822.00 814.24,1822.05 815.60,1821.35"/>
    </edge>
    <edge id=":119_0" function="internal">
        <lane id=":119_0_0" index="0" speed="6.16" length="10.36" width="3.30" shape="860.87,1589.33 857.86,1587.84 855.55,1587.68 853.94,1588.87 853.03,1591.39"/>
    </edge>
    <edge id=":119_1" function="internal">
        <lane id=":119_1_0" index="0" speed="16.00" length="17.60" width="3.30" shape="860.87,1589.33 857.23,1587.30 852.96,1585.45 848.53,1584.05 844.45,1583.36"/>
    </edge>
    <edge id=":119_2" function="internal">
        <lane id=":119_2_0" index="0" speed="14.38" length="19.03" width="3.30" shape="860.87,1589.33 857.48,1586.54 854.02,1582.69 851.15,1578.43 849.51,1574.42"/>
    </edge>
    <edge id=":119_3" function="internal">
        <lane id=":119_3_0" index="0" speed="7.46" length="18.01" width="3.30" shape="860.87,1589.33 856.62,1585.77 855.42,1582.52 857.25,1579.58 862.12,1576.94"/>
    </edge>
    <edge id=":119_4" function="internal">
        <lane id=":119_4_0" index="0" speed="5.62" length="9.51" width="3.30" shape="863.32,1580.01 860.74,1581.41 859.78,1582.96 860.42,1584.68 862.66,1586.55"/>
    </edge>
    <edge id=":119_5" function="internal">
        <lane id=":119_5_0" index="0" speed="10.96" length="16.06" width="3.30" shape="863.32,1580.01 859.34,1582.02 856.30,1584.59 854.20,1587.71 853.03,1591.39"/>
    </edge>
    <edge id=":119_6" function="internal">
        <lane id=":119_6_0" index="0" speed="16.00" length="19.25" width="3.30" shape="863.32,1580.01 859.10,1581.35 854.01,1582.49 848.85,1583.23 844.45,1583.36"/>
    </edge>
    <edge id=":119_7" function="internal">
        <lane id=":119_7_0" index="0" speed="8.41" length="17.58" width="3.30" shape="863.32,1580.01 858.12,1581.35 854.09,1580.86 851.22,1578.55 849.51,1574.42"/>
    </edge>
    <edge id=":119_8" function="internal">
        <lane id=":119_8_0" index="0" speed="6.96" length="11.67" width="3.30" shape="852.73,1573.70 853.85,1576.28 855.79,1577.68 858.54,1577.90 862.12,1576.94"/>
    </edge>
    <edge id=":119_9" function="internal">
        <lane id=":119_9_0" index="0" speed="13.44" length="16.56" width="3.30" shape="852.73,1573.70 854.15,1577.39 856.53,1580.94 859.49,1584.09 862.66,1586.55"/>
    </edge>
    <edge id=":119_10" function="internal">
        <lane id=":119_10_0" index="0" speed="16.00" length="17.77" width="3.30" shape="852.73,1573.70 853.36,1577.83 853.61,1582.53 853.50,1587.24 853.03,1591.39"/>
    </edge>
    <edge id=":119_11" function="internal">
        <lane id=":119_11_0" index="0" speed="7.66" length="5.22" width="3.30" shape="852.73,1573.70 853.08,1578.19 852.81,1578.85"/>
    </edge>
    <edge id=":119_20" function="internal">
        <lane id=":119_20_0" index="0" speed="7.66" length="10.49" width="3.30" shape="852.81,1578.85 851.82,1581.30 848.94,1583.02 844.45,1583.36"/>
    </edge>
    <edge id=":119_12" function="internal">
        <lane id=":119_12_0" index="0" speed="6.02" length="9.18" width="3.30" shape="844.67,1580.07 847.30,1579.87 848.98,1578.86 849.72,1577.05 849.51,1574.42"/>
    </edge>
    <edge id=":119_13" function="internal">
        <lane id=":119_13_0" index="0" speed="16.00" length="17.83" width="3.30" shape="844.67,1580.07 848.85,1579.97 853.52,1579.31 858.13,1578.24 862.12,1576.94"/>
    </edge>
    <edge id=":119_14" function="internal">
        <lane id=":119_14_0" index="0" speed="16.00" length="19.24" width="3.30" shape="844.67,1580.07 849.00,1580.84 853.96,1582.42 858.77,1584.44 862.66,1586.55"/>
    </edge>
    <edge id=":119_15" function="internal">
        <lane id=":119_15_0" index="0" speed="8.28" length="16.47" width="3.30" shape="844.67,1580.07 849.03,1581.03 851.87,1583.24 853.21,1586.69 853.03,1591.39"/>
    </edge>
    <edge id=":119_16" function="internal">
        <lane id=":119_16_0" index="0" speed="6.80" length="10.73" width="3.30" shape="849.78,1590.82 849.91,1587.72 849.07,1585.44 847.25,1583.99 844.45,1583.36"/>
    </edge>
    <edge id=":119_17" function="internal">
        <lane id=":119_17_0" index="0" speed="16.00" length="16.49" width="3.30" shape="849.78,1590.82 850.26,1586.87 850.38,1582.61 850.13,1578.35 849.51,1574.42"/>
    </edge>
    <edge id=":119_18" function="internal">
        <lane id=":119_18_0" index="0" speed="12.02" length="4.03" width="3.30" shape="849.78,1590.82 850.98,1586.98"/>
    </edge>
    <edge id=":119_19" function="internal">
        <lane id=":119_19_0" index="0" speed="7.79" length="3.53" width="3.30" shape="849.78,1590.82 850.93,1587.48"/>
    </edge>
    <edge id=":119_21" function="internal">
        <lane id=":119_21_0" index="0" speed="12.02" length="15.42" width="3.30" shape="850.98,1586.98 851.19,1586.30 853.72,1582.48 857.36,1579.36 862.12,1576.94"/>
    </edge>
    <edge id=":119_22" function="internal">
        <lane id=":119_22_0" index="0" speed="7.79" length="13.89" width="3.30" shape="850.93,1587.48 851.33,1586.32 853.99,1584.11 857.76,1584.19 862.66,1586.55"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.25" length="9.14" width="3.30" shape="817.06,1359.43 816.52,1356.93 815.31,1355.32 813.43,1354.62 810.88,1354.81"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="16.00" length="18.73" width="3.30" shape="817.06,1359.43 817.35,1355.14 818.52,1350.25 820.22,1345.49 822.15,1341.59"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="8.75" length="16.72" width="3.30" shape="817.06,1359.43 817.98,1355.86 820.72,1352.54 824.48,1350.01 828.50,1348.79"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="7.62" length="12.43" width="3.30" shape="828.84,1352.07 824.96,1352.86 822.26,1354.31 820.72,1356.42 820.36,1359.20"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="16.00" length="18.17" width="3.30" shape="828.84,1352.07 824.62,1352.56 819.82,1353.22 815.04,1353.99 810.88,1354.81"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="7.46" length="5.32" width="3.30" shape="828.84,1352.07 823.51,1351.95"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" speed="7.46" length="12.78" width="3.30" shape="823.51,1351.95 823.26,1351.94 820.28,1350.15 819.91,1346.70 822.15,1341.59"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="5.61" length="9.53" width="3.30" shape="824.98,1343.27 823.81,1345.96 824.00,1347.78 825.57,1348.72 828.50,1348.79"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="16.00" length="16.78" width="3.30" shape="824.98,1343.27 823.13,1346.87 821.58,1350.98 820.57,1355.21 820.36,1359.20"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="13.72" length="18.53" width="3.30" shape="824.98,1343.27 822.15,1346.99 818.41,1350.51 814.44,1353.30 810.88,1354.81"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="12.79" length="16.03" width="3.30" shape="810.16,1351.59 813.52,1350.38 816.63,1348.32 819.51,1345.38 822.15,1341.59"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" speed="16.00" length="18.56" width="3.30" shape="810.16,1351.59 814.39,1350.76 819.30,1349.97 824.22,1349.29 828.50,1348.79"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="7.83" length="4.56" width="3.30" shape="810.16,1351.59 814.37,1351.27 814.69,1351.39"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" speed="7.83" length="10.50" width="3.30" shape="814.69,1351.39 817.47,1352.43 819.47,1355.08 820.36,1359.20"/>
    </edge>
    <edge id=":248_0" function="internal">
        <lane id=":248_0_0" index="0" speed="6.50" length="13.97" width="3.30" shape="966.88,1530.90 970.53,1533.35 971.68,1535.66 970.30,1537.86 966.42,1539.92"/>
    </edge>
    <edge id=":248_1" function="internal">
        <lane id=":248_1_0" index="0" speed="4.14" length="4.66" width="3.30" shape="965.22,1536.84 966.52,1536.16 966.98,1535.43 966.59,1534.65 965.38,1533.84"/>
    </edge>
    <edge id=":256_0" function="internal">
        <lane id=":256_0_0" index="0" speed="14.04" length="15.70" width="3.30" shape="619.41,1568.38 615.60,1568.63 611.77,1569.72 608.14,1571.43 604.88,1573.56"/>
    </edge>
    <edge id=":256_1" function="internal">
        <lane id=":256_1_0" index="0" speed="16.00" length="17.99" width="3.30" shape="619.41,1568.38 615.23,1567.84 610.56,1566.85 605.95,1565.58 601.95,1564.24"/>
    </edge>
    <edge id=":256_2" function="internal">
        <lane id=":256_2_0" index="0" speed="7.98" length="4.75" width="3.30" shape="619.41,1568.38 615.38,1567.50 614.88,1567.12"/>
    </edge>
    <edge id=":256_12" function="internal">
        <lane id=":256_12_0" index="0" speed="7.98" length="10.39" width="3.30" shape="614.88,1567.12 612.73,1565.48 611.46,1562.33 611.58,1558.05"/>
    </edge>
    <edge id=":256_3" function="internal">
        <lane id=":256_3_0" index="0" speed="6.43" length="9.43" width="3.30" shape="614.83,1558.59 614.75,1561.29 615.53,1563.27 617.15,1564.54 619.63,1565.09"/>
    </edge>
    <edge id=":256_4" function="internal">
        <lane id=":256_4_0" index="0" speed="14.32" length="18.27" width="3.30" shape="614.83,1558.59 613.50,1562.58 611.05,1566.79 608.01,1570.64 604.88,1573.56"/>
    </edge>
    <edge id=":256_5" function="internal">
        <lane id=":256_5_0" index="0" speed="8.12" length="16.82" width="3.30" shape="614.83,1558.59 613.41,1562.65 610.79,1564.95 606.97,1565.48 601.95,1564.24"/>
    </edge>
    <edge id=":256_6" function="internal">
        <lane id=":256_6_0" index="0" speed="6.61" length="10.72" width="3.30" shape="603.11,1561.15 606.45,1562.02 608.97,1561.79 610.68,1560.46 611.58,1558.05"/>
    </edge>
    <edge id=":256_7" function="internal">
        <lane id=":256_7_0" index="0" speed="16.00" length="17.02" width="3.30" shape="603.11,1561.15 606.97,1562.47 611.25,1563.66 615.60,1564.58 619.63,1565.09"/>
    </edge>
    <edge id=":256_8" function="internal">
        <lane id=":256_8_0" index="0" speed="7.47" length="4.51" width="3.30" shape="603.11,1561.15 607.09,1563.28"/>
    </edge>
    <edge id=":256_13" function="internal">
        <lane id=":256_13_0" index="0" speed="7.47" length="12.98" width="3.30" shape="607.09,1563.28 607.79,1563.65 609.64,1566.55 608.67,1569.85 604.88,1573.56"/>
    </edge>
    <edge id=":256_9" function="internal">
        <lane id=":256_9_0" index="0" speed="5.67" length="9.41" width="3.30" shape="602.90,1570.92 604.94,1568.92 605.46,1567.14 604.47,1565.58 601.95,1564.24"/>
    </edge>
    <edge id=":256_10" function="internal">
        <lane id=":256_10_0" index="0" speed="13.36" length="15.84" width="3.30" shape="602.90,1570.92 605.83,1568.33 608.43,1565.21 610.44,1561.72 611.58,1558.05"/>
    </edge>
    <edge id=":256_11" function="internal">
        <lane id=":256_11_0" index="0" speed="15.00" length="17.97" width="3.30" shape="602.90,1570.92 606.50,1568.69 610.89,1566.75 615.47,1565.44 619.63,1565.09"/>
    </edge>
    <edge id=":260_0" function="internal">
        <lane id=":260_0_0" index="0" speed="9.39" length="13.14" width="3.30" shape="1702.36,1365.55 1699.67,1365.15 1696.84,1365.79 1693.87,1367.46 1690.77,1370.17"/>
    </edge>
    <edge id=":260_1" function="internal">
        <lane id=":260_1_0" index="0" speed="16.00" length="16.43" width="3.30" shape="1702.36,1365.55 1698.57,1364.35 1694.48,1363.25 1690.35,1362.26 1686.46,1361.43"/>
    </edge>
    <edge id=":260_2" function="internal">
        <lane id=":260_2_0" index="0" speed="8.88" length="3.74" width="3.30" shape="1702.36,1365.55 1699.15,1363.86 1699.08,1363.78"/>
    </edge>
    <edge id=":260_12" function="internal">
        <lane id=":260_12_0" index="0" speed="8.88" length="10.72" width="3.30" shape="1699.08,1363.78 1696.98,1361.38 1695.85,1358.10 1695.76,1354.03"/>
    </edge>
    <edge id=":260_3" function="internal">
        <lane id=":260_3_0" index="0" speed="7.48" length="10.01" width="3.30" shape="1699.04,1354.35 1699.09,1357.23 1699.84,1359.54 1701.29,1361.27 1703.44,1362.43"/>
    </edge>
    <edge id=":260_4" function="internal">
        <lane id=":260_4_0" index="0" speed="15.52" length="18.09" width="3.30" shape="1699.04,1354.35 1698.04,1358.42 1696.04,1362.79 1693.48,1366.89 1690.77,1370.17"/>
    </edge>
    <edge id=":260_5" function="internal">
        <lane id=":260_5_0" index="0" speed="8.36" length="16.81" width="3.30" shape="1699.04,1354.35 1697.92,1358.34 1695.44,1360.85 1691.63,1361.88 1686.46,1361.43"/>
    </edge>
    <edge id=":260_6" function="internal">
        <lane id=":260_6_0" index="0" speed="6.90" length="11.09" width="3.30" shape="1687.12,1358.19 1690.69,1358.55 1693.32,1357.98 1695.01,1356.47 1695.76,1354.03"/>
    </edge>
    <edge id=":260_7" function="internal">
        <lane id=":260_7_0" index="0" speed="16.00" length="16.87" width="3.30" shape="1687.12,1358.19 1691.07,1359.05 1695.35,1360.07 1699.59,1361.22 1703.44,1362.43"/>
    </edge>
    <edge id=":260_8" function="internal">
        <lane id=":260_8_0" index="0" speed="7.47" length="5.34" width="3.30" shape="1687.12,1358.19 1692.17,1359.93"/>
    </edge>
    <edge id=":260_13" function="internal">
        <lane id=":260_13_0" index="0" speed="7.47" length="12.23" width="3.30" shape="1692.17,1359.93 1694.46,1362.50 1694.00,1365.91 1690.77,1370.17"/>
    </edge>
    <edge id=":260_9" function="internal">
        <lane id=":260_9_0" index="0" speed="5.66" length="9.43" width="3.30" shape="1688.42,1367.85 1690.15,1365.57 1690.40,1363.74 1689.17,1362.36 1686.46,1361.43"/>
    </edge>
    <edge id=":260_10" function="internal">
        <lane id=":260_10_0" index="0" speed="14.57" length="15.90" width="3.30" shape="1688.42,1367.85 1690.98,1364.89 1693.23,1361.47 1694.90,1357.79 1695.76,1354.03"/>
    </edge>
    <edge id=":260_11" function="internal">
        <lane id=":260_11_0" index="0" speed="10.57" length="16.86" width="3.30" shape="1688.42,1367.85 1692.29,1364.54 1696.08,1362.53 1699.80,1361.83 1703.44,1362.43"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" speed="16.00" length="17.11" width="3.30" shape="826.57,1471.75 825.71,1467.76 824.86,1463.37 824.16,1458.95 823.72,1454.90"/>
    </edge>
    <edge id=":31_1" function="internal">
        <lane id=":31_1_0" index="0" speed="7.47" length="5.82" width="3.30" shape="826.57,1471.75 825.99,1465.96"/>
    </edge>
    <edge id=":31_6" function="internal">
        <lane id=":31_6_0" index="0" speed="7.47" length="12.82" width="3.30" shape="825.99,1465.96 827.42,1462.77 830.87,1462.17 836.34,1464.18"/>
    </edge>
    <edge id=":31_2" function="internal">
        <lane id=":31_2_0" index="0" speed="5.57" length="9.64" width="3.30" shape="834.84,1467.12 832.01,1466.08 830.23,1466.39 829.49,1468.04 829.79,1471.03"/>
    </edge>
    <edge id=":31_3" function="internal">
        <lane id=":31_3_0" index="0" speed="11.31" length="17.21" width="3.30" shape="834.84,1467.12 830.15,1464.32 826.73,1461.34 824.59,1458.20 823.72,1454.90"/>
    </edge>
    <edge id=":31_4" function="internal">
        <lane id=":31_4_0" index="0" speed="10.19" length="13.83" width="3.30" shape="827.01,1454.67 827.72,1457.11 829.51,1459.51 832.39,1461.86 836.34,1464.18"/>
    </edge>
    <edge id=":31_5" function="internal">
        <lane id=":31_5_0" index="0" speed="16.00" length="16.61" width="3.30" shape="827.01,1454.67 827.44,1458.64 828.12,1462.89 828.94,1467.12 829.79,1471.03"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" speed="5.58" length="9.60" width="3.30" shape="945.36,990.71 943.14,988.72 941.36,988.34 940.04,989.59 939.17,992.45"/>
    </edge>
    <edge id=":33_1" function="internal">
        <lane id=":33_1_0" index="0" speed="10.02" length="16.19" width="3.30" shape="945.36,990.71 942.04,987.67 938.52,985.91 934.80,985.42 930.88,986.21"/>
    </edge>
    <edge id=":33_2" function="internal">
        <lane id=":33_2_0" index="0" speed="16.00" length="19.87" width="3.30" shape="945.36,990.71 932.06,975.95"/>
    </edge>
    <edge id=":33_3" function="internal">
        <lane id=":33_3_0" index="0" speed="8.57" length="5.65" width="3.30" shape="945.36,990.71 942.18,986.19 942.14,986.07"/>
    </edge>
    <edge id=":33_20" function="internal">
        <lane id=":33_20_0" index="0" speed="8.57" length="11.82" width="3.30" shape="942.14,986.07 940.98,982.16 941.77,978.63 944.56,975.60"/>
    </edge>
    <edge id=":33_4" function="internal">
        <lane id=":33_4_0" index="0" speed="7.16" length="11.86" width="3.30" shape="946.52,978.25 944.85,980.19 944.52,982.54 945.51,985.33 947.85,988.54"/>
    </edge>
    <edge id=":33_5" function="internal">
        <lane id=":33_5_0" index="0" speed="13.55" length="16.29" width="3.30" shape="946.52,978.25 943.79,981.03 941.66,984.61 940.12,988.57 939.17,992.45"/>
    </edge>
    <edge id=":33_6" function="internal">
        <lane id=":33_6_0" index="0" speed="16.00" length="17.59" width="3.30" shape="946.52,978.25 943.04,980.51 938.96,982.72 934.74,984.68 930.88,986.21"/>
    </edge>
    <edge id=":33_7" function="internal">
        <lane id=":33_7_0" index="0" speed="8.92" length="16.28" width="3.30" shape="946.52,978.25 942.88,980.13 939.25,980.37 935.65,978.97 932.06,975.95"/>
    </edge>
    <edge id=":33_8" function="internal">
        <lane id=":33_8_0" index="0" speed="7.55" length="11.39" width="3.30" shape="934.48,973.70 937.04,975.89 939.57,976.94 942.08,976.84 944.56,975.60"/>
    </edge>
    <edge id=":33_9" function="internal">
        <lane id=":33_9_0" index="0" speed="16.00" length="19.97" width="3.30" shape="934.48,973.70 947.85,988.54"/>
    </edge>
    <edge id=":33_10" function="internal">
        <lane id=":33_10_0" index="0" speed="13.08" length="5.41" width="3.30" shape="934.48,973.70 937.29,977.57 937.52,978.15"/>
    </edge>
    <edge id=":33_11" function="internal">
        <lane id=":33_11_0" index="0" speed="7.64" length="4.80" width="3.30" shape="934.48,973.70 937.20,977.65"/>
    </edge>
    <edge id=":33_21" function="internal">
        <lane id=":33_21_0" index="0" speed="13.08" length="14.63" width="3.30" shape="937.52,978.15 939.01,981.99 939.64,986.95 939.17,992.45"/>
    </edge>
    <edge id=":33_22" function="internal">
        <lane id=":33_22_0" index="0" speed="7.64" length="12.04" width="3.30" shape="937.20,977.65 937.51,981.05 935.40,983.90 930.88,986.21"/>
    </edge>
    <edge id=":33_12" function="internal">
        <lane id=":33_12_0" index="0" speed="5.97" length="9.70" width="3.30" shape="929.78,983.10 932.44,981.76 933.71,980.12 933.59,978.18 932.06,975.95"/>
    </edge>
    <edge id=":33_13" function="internal">
        <lane id=":33_13_0" index="0" speed="16.00" length="16.62" width="3.30" shape="929.78,983.10 933.51,981.64 937.43,979.83 941.21,977.79 944.56,975.60"/>
    </edge>
    <edge id=":33_14" function="internal">
        <lane id=":33_14_0" index="0" speed="11.12" length="20.15" width="3.30" shape="929.78,983.10 934.71,982.09 939.37,982.66 943.75,984.81 947.85,988.54"/>
    </edge>
    <edge id=":33_15" function="internal">
        <lane id=":33_15_0" index="0" speed="7.66" length="17.95" width="3.30" shape="929.78,983.10 934.77,982.12 938.01,983.35 939.47,986.79 939.17,992.45"/>
    </edge>
    <edge id=":33_16" function="internal">
        <lane id=":33_16_0" index="0" speed="5.95" length="10.23" width="3.30" shape="935.92,991.88 936.13,988.54 935.36,986.49 933.61,985.71 930.88,986.21"/>
    </edge>
    <edge id=":33_17" function="internal">
        <lane id=":33_17_0" index="0" speed="12.08" length="16.99" width="3.30" shape="935.92,991.88 936.33,987.16 935.83,982.93 934.40,979.19 932.06,975.95"/>
    </edge>
    <edge id=":33_18" function="internal">
        <lane id=":33_18_0" index="0" speed="14.49" length="18.71" width="3.30" shape="935.92,991.88 937.07,987.67 939.05,983.00 941.63,978.70 944.56,975.60"/>
    </edge>
    <edge id=":33_19" function="internal">
        <lane id=":33_19_0" index="0" speed="7.47" length="18.50" width="3.30" shape="935.92,991.88 937.59,986.37 940.14,983.98 943.56,984.70 947.85,988.54"/>
    </edge>
    <edge id=":377_0" function="internal">
        <lane id=":377_0_0" index="0" speed="12.63" length="14.81" width="3.30" shape="1889.87,1435.97 1888.01,1432.97 1885.54,1430.44 1882.46,1428.36 1878.77,1426.75"/>
    </edge>
    <edge id=":377_1" function="internal">
        <lane id=":377_1_0" index="0" speed="16.00" length="17.37" width="3.30" shape="1889.87,1435.97 1888.33,1432.16 1887.02,1427.79 1886.03,1423.32 1885.44,1419.24"/>
    </edge>
    <edge id=":377_2" function="internal">
        <lane id=":377_2_0" index="0" speed="7.86" length="4.92" width="3.30" shape="1889.87,1435.97 1888.61,1431.94 1888.70,1431.25"/>
    </edge>
    <edge id=":377_12" function="internal">
        <lane id=":377_12_0" index="0" speed="7.86" length="10.31" width="3.30" shape="1888.70,1431.25 1889.07,1428.64 1891.25,1426.08 1895.15,1424.26"/>
    </edge>
    <edge id=":377_3" function="internal">
        <lane id=":377_3_0" index="0" speed="6.28" length="9.29" width="3.30" shape="1896.12,1427.42 1893.72,1428.53 1892.37,1430.09 1892.08,1432.09 1892.84,1434.54"/>
    </edge>
    <edge id=":377_4" function="internal">
        <lane id=":377_4_0" index="0" speed="16.00" length="17.56" width="3.30" shape="1896.12,1427.42 1892.05,1428.16 1887.42,1428.24 1882.80,1427.75 1878.77,1426.75"/>
    </edge>
    <edge id=":377_5" function="internal">
        <lane id=":377_5_0" index="0" speed="7.63" length="14.75" width="3.30" shape="1896.12,1427.42 1892.70,1427.32 1889.33,1425.49 1886.68,1422.59 1885.44,1419.24"/>
    </edge>
    <edge id=":377_6" function="internal">
        <lane id=":377_6_0" index="0" speed="6.40" length="10.00" width="3.30" shape="1888.73,1418.93 1889.38,1421.92 1890.67,1423.81 1892.59,1424.59 1895.15,1424.26"/>
    </edge>
    <edge id=":377_7" function="internal">
        <lane id=":377_7_0" index="0" speed="16.00" length="16.20" width="3.30" shape="1888.73,1418.93 1889.26,1422.84 1890.15,1426.91 1891.35,1430.90 1892.84,1434.54"/>
    </edge>
    <edge id=":377_8" function="internal">
        <lane id=":377_8_0" index="0" speed="7.54" length="4.13" width="3.30" shape="1888.73,1418.93 1888.55,1423.06"/>
    </edge>
    <edge id=":377_13" function="internal">
        <lane id=":377_13_0" index="0" speed="7.54" length="12.38" width="3.30" shape="1888.55,1423.06 1888.52,1423.79 1886.79,1426.71 1883.54,1427.70 1878.77,1426.75"/>
    </edge>
    <edge id=":377_9" function="internal">
        <lane id=":377_9_0" index="0" speed="5.82" length="9.27" width="3.30" shape="1879.85,1423.63 1882.53,1424.16 1884.35,1423.61 1885.32,1421.97 1885.44,1419.24"/>
    </edge>
    <edge id=":377_10" function="internal">
        <lane id=":377_10_0" index="0" speed="15.39" length="15.54" width="3.30" shape="1879.85,1423.63 1883.57,1424.62 1887.48,1425.11 1891.41,1425.01 1895.15,1424.26"/>
    </edge>
    <edge id=":377_11" function="internal">
        <lane id=":377_11_0" index="0" speed="13.60" length="17.23" width="3.30" shape="1879.85,1423.63 1883.58,1425.47 1887.39,1428.24 1890.68,1431.44 1892.84,1434.54"/>
    </edge>
    <edge id=":389_0" function="internal">
        <lane id=":389_0_0" index="0" speed="9.62" length="1.89" width="3.30" shape="1604.21,1458.02 1603.82,1458.42 1603.52,1458.66 1603.18,1458.85 1602.67,1459.08"/>
    </edge>
    <edge id=":389_1" function="internal">
        <lane id=":389_1_0" index="0" speed="16.00" length="0.63" width="3.30" shape="1601.35,1456.06 1601.52,1455.98 1601.63,1455.92 1601.73,1455.84 1601.86,1455.71"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" speed="9.82" length="11.88" width="3.30" shape="1090.07,1153.85 1087.88,1152.77 1085.24,1152.38 1082.16,1152.69 1078.63,1153.69"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" speed="16.00" length="14.90" width="3.30" shape="1090.07,1153.85 1087.15,1151.54 1084.42,1149.03 1081.82,1146.36 1079.32,1143.59"/>
    </edge>
    <edge id=":39_2" function="internal">
        <lane id=":39_2_0" index="0" speed="16.00" length="14.16" width="3.30" shape="1081.80,1141.41 1084.22,1144.11 1086.62,1146.60 1089.17,1148.94 1092.01,1151.18"/>
    </edge>
    <edge id=":39_3" function="internal">
        <lane id=":39_3_0" index="0" speed="7.58" length="4.58" width="3.30" shape="1081.80,1141.41 1084.31,1145.24"/>
    </edge>
    <edge id=":39_6" function="internal">
        <lane id=":39_6_0" index="0" speed="7.58" length="11.61" width="3.30" shape="1084.31,1145.24 1084.39,1145.35 1084.72,1148.72 1082.80,1151.50 1078.63,1153.69"/>
    </edge>
    <edge id=":39_4" function="internal">
        <lane id=":39_4_0" index="0" speed="5.89" length="9.23" width="3.30" shape="1077.51,1150.59 1079.89,1149.34 1080.99,1147.75 1080.80,1145.83 1079.32,1143.59"/>
    </edge>
    <edge id=":39_5" function="internal">
        <lane id=":39_5_0" index="0" speed="11.01" length="15.08" width="3.30" shape="1077.51,1150.59 1081.85,1149.39 1085.71,1149.09 1089.09,1149.69 1092.01,1151.18"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="5.89" length="9.23" width="3.30" shape="902.31,1224.98 900.38,1223.10 898.54,1222.54 896.78,1223.31 895.09,1225.41"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="16.00" length="19.88" width="3.30" shape="902.31,1224.98 889.81,1209.51"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="14.13" length="4.96" width="3.30" shape="902.31,1224.98 899.87,1220.93 899.80,1220.71"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="7.87" length="4.40" width="3.30" shape="902.31,1224.98 900.18,1221.13"/>
    </edge>
    <edge id=":4_20" function="internal">
        <lane id=":4_20_0" index="0" speed="14.13" length="15.22" width="3.30" shape="899.80,1220.71 898.43,1216.38 897.96,1211.31 898.49,1205.74"/>
    </edge>
    <edge id=":4_21" function="internal">
        <lane id=":4_21_0" index="0" speed="7.87" length="12.53" width="3.30" shape="900.18,1221.13 900.04,1220.87 900.02,1217.36 902.26,1214.45 906.76,1212.12"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="6.28" length="10.29" width="3.30" shape="907.87,1215.23 905.07,1216.65 903.65,1218.42 903.59,1220.52 904.92,1222.96"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="14.78" length="16.59" width="3.30" shape="907.87,1215.23 904.25,1216.93 900.68,1219.34 897.51,1222.25 895.09,1225.41"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="11.01" length="20.30" width="3.30" shape="907.87,1215.23 902.92,1216.25 898.26,1215.64 893.89,1213.39 889.81,1209.51"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="7.68" length="18.11" width="3.30" shape="907.87,1215.23 902.87,1216.23 899.63,1214.98 898.18,1211.49 898.49,1205.74"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" speed="5.97" length="10.35" width="3.30" shape="901.74,1206.31 901.52,1209.72 902.28,1211.83 904.03,1212.63 906.76,1212.12"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="13.16" length="17.44" width="3.30" shape="901.74,1206.31 901.27,1211.18 901.64,1215.58 902.86,1219.51 904.92,1222.96"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" speed="16.00" length="20.29" width="3.30" shape="901.74,1206.31 900.70,1210.77 899.05,1216.10 897.09,1221.31 895.09,1225.41"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" speed="7.47" length="18.73" width="3.30" shape="901.74,1206.31 900.05,1211.92 897.50,1214.33 894.08,1213.52 889.81,1209.51"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" speed="5.56" length="9.65" width="3.30" shape="892.34,1207.39 894.54,1209.46 896.30,1209.87 897.62,1208.64 898.49,1205.74"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" speed="9.89" length="16.25" width="3.30" shape="892.34,1207.39 895.64,1210.55 899.14,1212.39 902.84,1212.91 906.76,1212.12"/>
    </edge>
    <edge id=":4_14" function="internal">
        <lane id=":4_14_0" index="0" speed="16.00" length="20.01" width="3.30" shape="892.34,1207.39 904.92,1222.96"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" speed="10.60" length="6.25" width="3.30" shape="892.34,1207.39 894.78,1211.57 895.15,1212.93"/>
    </edge>
    <edge id=":4_22" function="internal">
        <lane id=":4_22_0" index="0" speed="10.60" length="12.79" width="3.30" shape="895.15,1212.93 896.14,1216.53 896.29,1221.43 895.09,1225.41"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" speed="9.59" length="15.46" width="3.30" shape="892.26,1223.73 893.58,1220.36 893.61,1216.87 892.36,1213.25 889.81,1209.51"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" speed="16.00" length="19.10" width="3.30" shape="892.26,1223.73 894.19,1219.80 896.01,1214.97 897.51,1210.03 898.49,1205.74"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" speed="15.72" length="18.80" width="3.30" shape="892.26,1223.73 894.94,1220.34 898.70,1216.95 902.87,1214.05 906.76,1212.12"/>
    </edge>
    <edge id=":4_19" function="internal">
        <lane id=":4_19_0" index="0" speed="7.58" length="16.20" width="3.30" shape="892.26,1223.73 895.21,1220.04 898.31,1218.69 901.54,1219.66 904.92,1222.96"/>
    </edge>
    <edge id=":406_0" function="internal">
        <lane id=":406_0_0" index="0" speed="6.25" length="6.43" width="3.30" shape="1935.57,1522.43 1933.87,1522.49 1932.42,1522.06 1931.23,1521.13 1930.29,1519.70"/>
    </edge>
    <edge id=":406_1" function="internal">
        <lane id=":406_1_0" index="0" speed="4.00" length="2.14" width="3.30" shape="1933.27,1518.27 1933.58,1518.74 1933.98,1519.05 1934.46,1519.20 1935.03,1519.18"/>
    </edge>
    <edge id=":412_0" function="internal">
        <lane id=":412_0_0" index="0" speed="6.39" length="5.22" width="3.30" shape="2109.32,1359.92 2108.87,1361.19 2108.16,1362.23 2107.18,1363.01 2105.94,1363.55"/>
    </edge>
    <edge id=":412_1" function="internal">
        <lane id=":412_1_0" index="0" speed="4.08" length="1.74" width="3.30" shape="2104.97,1360.40 2105.39,1360.22 2105.71,1359.95 2105.95,1359.61 2106.10,1359.18"/>
    </edge>
    <edge id=":414_0" function="internal">
        <lane id=":414_0_0" index="0" speed="15.37" length="14.37" width="3.30" shape="1874.43,1302.45 1873.59,1298.96 1871.97,1295.86 1869.84,1292.98 1867.47,1290.14"/>
    </edge>
    <edge id=":414_1" function="internal">
        <lane id=":414_1_0" index="0" speed="16.00" length="16.13" width="3.30" shape="1874.43,1302.45 1874.37,1298.54 1874.79,1294.43 1875.49,1290.33 1876.30,1286.48"/>
    </edge>
    <edge id=":414_2" function="internal">
        <lane id=":414_2_0" index="0" speed="16.00" length="15.11" width="3.30" shape="1879.53,1287.19 1878.72,1290.89 1878.04,1294.63 1877.65,1298.39 1877.72,1302.14"/>
    </edge>
    <edge id=":414_3" function="internal">
        <lane id=":414_3_0" index="0" speed="7.46" length="5.34" width="3.30" shape="1879.53,1287.19 1877.74,1292.23"/>
    </edge>
    <edge id=":414_6" function="internal">
        <lane id=":414_6_0" index="0" speed="7.46" length="12.93" width="3.30" shape="1877.74,1292.23 1877.63,1292.52 1874.99,1294.79 1871.60,1294.00 1867.47,1290.14"/>
    </edge>
    <edge id=":414_4" function="internal">
        <lane id=":414_4_0" index="0" speed="5.59" length="9.56" width="3.30" shape="1870.00,1288.02 1872.16,1290.04 1873.93,1290.45 1875.31,1289.27 1876.30,1286.48"/>
    </edge>
    <edge id=":414_5" function="internal">
        <lane id=":414_5_0" index="0" speed="16.00" length="16.29" width="3.30" shape="1870.00,1288.02 1872.49,1291.14 1874.88,1294.65 1876.76,1298.37 1877.72,1302.14"/>
    </edge>
    <edge id=":427_0" function="internal">
        <lane id=":427_0_0" index="0" speed="16.00" length="17.36" width="3.30" shape="1375.30,1619.22 1372.39,1622.10 1368.80,1624.90 1364.98,1627.42 1361.39,1629.47"/>
    </edge>
    <edge id=":427_1" function="internal">
        <lane id=":427_1_0" index="0" speed="9.45" length="4.22" width="3.30" shape="1375.30,1619.22 1372.41,1621.54 1371.92,1621.67"/>
    </edge>
    <edge id=":427_6" function="internal">
        <lane id=":427_6_0" index="0" speed="9.45" length="12.58" width="3.30" shape="1371.92,1621.67 1368.87,1622.43 1364.69,1621.89 1359.86,1619.91"/>
    </edge>
    <edge id=":427_2" function="internal">
        <lane id=":427_2_0" index="0" speed="8.16" length="12.31" width="3.30" shape="1361.39,1616.98 1365.09,1618.55 1368.22,1619.09 1370.78,1618.60 1372.78,1617.09"/>
    </edge>
    <edge id=":427_3" function="internal">
        <lane id=":427_3_0" index="0" speed="7.46" length="17.82" width="3.30" shape="1361.39,1616.98 1365.86,1620.11 1367.35,1623.23 1365.86,1626.35 1361.39,1629.47"/>
    </edge>
    <edge id=":427_4" function="internal">
        <lane id=":427_4_0" index="0" speed="5.63" length="9.47" width="3.30" shape="1359.86,1626.54 1362.23,1624.88 1363.03,1623.23 1362.24,1621.57 1359.86,1619.91"/>
    </edge>
    <edge id=":427_5" function="internal">
        <lane id=":427_5_0" index="0" speed="16.00" length="16.10" width="3.30" shape="1359.86,1626.54 1363.29,1624.62 1366.77,1622.38 1370.02,1619.85 1372.78,1617.09"/>
    </edge>
    <edge id=":437_0" function="internal">
        <lane id=":437_0_0" index="0" speed="10.88" length="16.85" width="3.30" shape="1789.81,1197.35 1786.77,1194.59 1783.21,1192.90 1779.11,1192.29 1774.47,1192.76"/>
    </edge>
    <edge id=":437_1" function="internal">
        <lane id=":437_1_0" index="0" speed="16.00" length="20.19" width="3.30" shape="1789.81,1197.35 1786.74,1193.98 1782.82,1190.07 1778.78,1186.29 1775.33,1183.31"/>
    </edge>
    <edge id=":437_2" function="internal">
        <lane id=":437_2_0" index="0" speed="13.87" length="19.66" width="3.30" shape="1789.81,1197.35 1787.00,1193.23 1785.20,1188.80 1784.42,1184.05 1784.66,1178.98"/>
    </edge>
    <edge id=":437_3" function="internal">
        <lane id=":437_3_0" index="0" speed="7.49" length="17.02" width="3.30" shape="1789.81,1197.35 1787.09,1193.05 1786.88,1189.63 1789.19,1187.11 1794.02,1185.49"/>
    </edge>
    <edge id=":437_4" function="internal">
        <lane id=":437_4_0" index="0" speed="5.73" length="9.34" width="3.30" shape="1794.65,1188.73 1792.00,1189.62 1790.73,1191.00 1790.84,1192.87 1792.34,1195.24"/>
    </edge>
    <edge id=":437_5" function="internal">
        <lane id=":437_5_0" index="0" speed="16.00" length="20.57" width="3.30" shape="1794.65,1188.73 1774.47,1192.76"/>
    </edge>
    <edge id=":437_6" function="internal">
        <lane id=":437_6_0" index="0" speed="13.84" length="5.45" width="3.30" shape="1794.65,1188.73 1789.62,1189.13 1789.22,1189.07"/>
    </edge>
    <edge id=":437_7" function="internal">
        <lane id=":437_7_0" index="0" speed="7.95" length="4.88" width="3.30" shape="1794.65,1188.73 1789.78,1188.96"/>
    </edge>
    <edge id=":437_20" function="internal">
        <lane id=":437_20_0" index="0" speed="13.84" length="15.27" width="3.30" shape="1789.22,1189.07 1784.73,1188.36 1779.96,1186.42 1775.33,1183.31"/>
    </edge>
    <edge id=":437_21" function="internal">
        <lane id=":437_21_0" index="0" speed="7.95" length="12.65" width="3.30" shape="1789.78,1188.96 1789.64,1188.97 1786.30,1187.43 1784.64,1184.10 1784.66,1178.98"/>
    </edge>
    <edge id=":437_8" function="internal">
        <lane id=":437_8_0" index="0" speed="6.38" length="10.78" width="3.30" shape="1787.92,1179.44 1787.91,1182.61 1788.92,1184.67 1790.96,1185.63 1794.02,1185.49"/>
    </edge>
    <edge id=":437_9" function="internal">
        <lane id=":437_9_0" index="0" speed="12.88" length="16.89" width="3.30" shape="1787.92,1179.44 1787.72,1183.80 1788.39,1187.89 1789.93,1191.70 1792.34,1195.24"/>
    </edge>
    <edge id=":437_10" function="internal">
        <lane id=":437_10_0" index="0" speed="10.96" length="20.30" width="3.30" shape="1787.92,1179.44 1786.50,1184.35 1783.79,1188.21 1779.78,1191.01 1774.47,1192.76"/>
    </edge>
    <edge id=":437_11" function="internal">
        <lane id=":437_11_0" index="0" speed="7.64" length="18.08" width="3.30" shape="1787.92,1179.44 1786.47,1184.41 1783.88,1186.71 1780.17,1186.34 1775.33,1183.31"/>
    </edge>
    <edge id=":437_12" function="internal">
        <lane id=":437_12_0" index="0" speed="5.91" length="10.20" width="3.30" shape="1777.40,1180.74 1780.21,1182.54 1782.36,1182.84 1783.84,1181.66 1784.66,1178.98"/>
    </edge>
    <edge id=":437_13" function="internal">
        <lane id=":437_13_0" index="0" speed="12.86" length="17.85" width="3.30" shape="1777.40,1180.74 1781.42,1183.45 1785.53,1185.14 1789.73,1185.82 1794.02,1185.49"/>
    </edge>
    <edge id=":437_14" function="internal">
        <lane id=":437_14_0" index="0" speed="16.00" length="20.83" width="3.30" shape="1777.40,1180.74 1780.92,1183.79 1785.12,1187.73 1789.20,1191.80 1792.34,1195.24"/>
    </edge>
    <edge id=":437_15" function="internal">
        <lane id=":437_15_0" index="0" speed="7.47" length="18.61" width="3.30" shape="1777.40,1180.74 1781.44,1184.91 1782.30,1188.30 1779.98,1190.92 1774.47,1192.76"/>
    </edge>
    <edge id=":437_16" function="internal">
        <lane id=":437_16_0" index="0" speed="5.57" length="9.63" width="3.30" shape="1773.81,1189.52 1776.66,1188.57 1777.86,1187.22 1777.42,1185.46 1775.33,1183.31"/>
    </edge>
    <edge id=":437_17" function="internal">
        <lane id=":437_17_0" index="0" speed="9.84" length="16.22" width="3.30" shape="1773.81,1189.52 1778.10,1188.13 1781.34,1185.90 1783.52,1182.85 1784.66,1178.98"/>
    </edge>
    <edge id=":437_18" function="internal">
        <lane id=":437_18_0" index="0" speed="16.00" length="20.60" width="3.30" shape="1773.81,1189.52 1794.02,1185.49"/>
    </edge>
    <edge id=":437_19" function="internal">
        <lane id=":437_19_0" index="0" speed="11.82" length="6.08" width="3.30" shape="1773.81,1189.52 1778.70,1189.34 1779.87,1189.57"/>
    </edge>
    <edge id=":437_22" function="internal">
        <lane id=":437_22_0" index="0" speed="11.82" length="13.94" width="3.30" shape="1779.87,1189.57 1784.00,1190.41 1788.83,1192.46 1792.34,1195.24"/>
    </edge>
    <edge id=":447_0" function="internal">
        <lane id=":447_0_0" index="0" speed="15.27" length="14.90" width="3.30" shape="446.62,1505.62 443.07,1504.29 439.46,1503.16 435.82,1502.61 432.19,1502.99"/>
    </edge>
    <edge id=":447_1" function="internal">
        <lane id=":447_1_0" index="0" speed="7.48" length="18.93" width="3.30" shape="446.62,1505.62 441.34,1502.88 439.44,1499.92 440.93,1496.73 445.81,1493.33"/>
    </edge>
    <edge id=":447_2" function="internal">
        <lane id=":447_2_0" index="0" speed="5.55" length="9.70" width="3.30" shape="447.37,1496.24 444.87,1497.98 444.11,1499.61 445.08,1501.13 447.78,1502.54"/>
    </edge>
    <edge id=":447_3" function="internal">
        <lane id=":447_3_0" index="0" speed="16.00" length="16.65" width="3.30" shape="447.37,1496.24 443.82,1498.11 439.94,1500.02 435.98,1501.73 432.19,1502.99"/>
    </edge>
    <edge id=":447_4" function="internal">
        <lane id=":447_4_0" index="0" speed="16.00" length="15.88" width="3.30" shape="431.34,1499.80 435.02,1498.58 438.74,1496.97 442.37,1495.15 445.81,1493.33"/>
    </edge>
    <edge id=":447_5" function="internal">
        <lane id=":447_5_0" index="0" speed="16.00" length="3.36" width="3.30" shape="431.34,1499.80 434.69,1499.50"/>
    </edge>
    <edge id=":447_6" function="internal">
        <lane id=":447_6_0" index="0" speed="16.00" length="13.52" width="3.30" shape="434.69,1499.50 435.29,1499.44 439.62,1500.03 443.92,1501.18 447.78,1502.54"/>
    </edge>
    <edge id=":451_0" function="internal">
        <lane id=":451_0_0" index="0" speed="6.56" length="8.63" width="3.30" shape="872.83,699.24 870.51,699.57 868.80,700.56 867.70,702.20 867.22,704.49"/>
    </edge>
    <edge id=":451_1" function="internal">
        <lane id=":451_1_0" index="0" speed="9.40" length="13.13" width="3.30" shape="872.83,699.24 869.22,698.87 866.22,697.73 863.82,695.82 862.03,693.13"/>
    </edge>
    <edge id=":451_2" function="internal">
        <lane id=":451_2_0" index="0" speed="8.04" length="9.41" width="3.30" shape="865.00,691.69 866.27,693.56 867.99,694.89 870.17,695.68 872.81,695.94"/>
    </edge>
    <edge id=":451_3" function="internal">
        <lane id=":451_3_0" index="0" speed="16.00" length="13.17" width="3.30" shape="865.00,691.69 866.32,694.89 867.06,697.91 867.32,701.02 867.22,704.49"/>
    </edge>
    <edge id=":451_4" function="internal">
        <lane id=":451_4_0" index="0" speed="15.74" length="11.48" width="3.30" shape="863.93,704.26 864.08,701.05 863.93,698.51 863.30,696.07 862.03,693.13"/>
    </edge>
    <edge id=":451_5" function="internal">
        <lane id=":451_5_0" index="0" speed="8.09" length="3.71" width="3.30" shape="863.93,704.26 864.70,700.63"/>
    </edge>
    <edge id=":451_6" function="internal">
        <lane id=":451_6_0" index="0" speed="8.09" length="9.96" width="3.30" shape="864.70,700.63 866.44,698.04 869.14,696.47 872.81,695.94"/>
    </edge>
    <edge id=":464_0" function="internal">
        <lane id=":464_0_0" index="0" speed="10.55" length="20.83" width="3.30" shape="1636.98,1081.65 1637.31,1075.83 1639.10,1071.20 1642.37,1067.73 1647.11,1065.44"/>
    </edge>
    <edge id=":464_1" function="internal">
        <lane id=":464_1_0" index="0" speed="7.49" length="8.91" width="3.30" shape="1636.98,1081.65 1637.29,1075.57 1638.83,1073.20"/>
    </edge>
    <edge id=":464_6" function="internal">
        <lane id=":464_6_0" index="0" speed="7.49" length="10.32" width="3.30" shape="1638.83,1073.20 1639.22,1072.61 1642.75,1072.75 1647.89,1076.00"/>
    </edge>
    <edge id=":464_2" function="internal">
        <lane id=":464_2_0" index="0" speed="5.54" length="9.77" width="3.30" shape="1645.81,1078.57 1643.20,1076.92 1641.41,1076.84 1640.43,1078.35 1640.28,1081.43"/>
    </edge>
    <edge id=":464_3" function="internal">
        <lane id=":464_3_0" index="0" speed="7.64" length="18.59" width="3.30" shape="1645.81,1078.57 1641.63,1074.30 1640.45,1070.69 1642.28,1067.74 1647.11,1065.44"/>
    </edge>
    <edge id=":464_4" function="internal">
        <lane id=":464_4_0" index="0" speed="5.88" length="10.38" width="3.30" shape="1648.09,1068.59 1645.54,1069.84 1644.66,1071.50 1645.44,1073.55 1647.89,1076.00"/>
    </edge>
    <edge id=":464_5" function="internal">
        <lane id=":464_5_0" index="0" speed="9.41" length="16.38" width="3.30" shape="1648.09,1068.59 1644.42,1070.38 1641.90,1073.12 1640.52,1076.80 1640.28,1081.43"/>
    </edge>
    <edge id=":468_0" function="internal">
        <lane id=":468_0_0" index="0" speed="6.20" length="10.08" width="3.30" shape="1816.79,1022.29 1814.04,1021.36 1811.93,1021.68 1810.48,1023.25 1809.67,1026.05"/>
    </edge>
    <edge id=":468_1" function="internal">
        <lane id=":468_1_0" index="0" speed="13.42" length="16.14" width="3.30" shape="1816.79,1022.29 1813.11,1020.93 1809.02,1020.25 1804.87,1020.27 1801.02,1021.01"/>
    </edge>
    <edge id=":468_2" function="internal">
        <lane id=":468_2_0" index="0" speed="7.53" length="16.56" width="3.30" shape="1816.79,1022.29 1812.76,1019.52 1811.21,1016.50 1812.12,1013.23 1815.50,1009.70"/>
    </edge>
    <edge id=":468_3" function="internal">
        <lane id=":468_3_0" index="0" speed="5.81" length="9.27" width="3.30" shape="1817.55,1012.29 1815.65,1014.27 1815.14,1016.10 1816.02,1017.79 1818.27,1019.34"/>
    </edge>
    <edge id=":468_4" function="internal">
        <lane id=":468_4_0" index="0" speed="13.52" length="16.17" width="3.30" shape="1817.55,1012.29 1814.76,1015.06 1812.40,1018.48 1810.64,1022.25 1809.67,1026.05"/>
    </edge>
    <edge id=":468_5" function="internal">
        <lane id=":468_5_0" index="0" speed="16.00" length="18.75" width="3.30" shape="1817.55,1012.29 1813.98,1014.75 1809.60,1017.26 1805.06,1019.46 1801.02,1021.01"/>
    </edge>
    <edge id=":468_6" function="internal">
        <lane id=":468_6_0" index="0" speed="16.00" length="17.55" width="3.30" shape="1800.04,1017.86 1803.92,1016.39 1808.09,1014.39 1812.10,1012.08 1815.50,1009.70"/>
    </edge>
    <edge id=":468_7" function="internal">
        <lane id=":468_7_0" index="0" speed="14.38" length="3.83" width="3.30" shape="1800.04,1017.86 1803.82,1017.22"/>
    </edge>
    <edge id=":468_8" function="internal">
        <lane id=":468_8_0" index="0" speed="7.53" length="3.81" width="3.30" shape="1800.04,1017.86 1803.79,1017.23"/>
    </edge>
    <edge id=":468_12" function="internal">
        <lane id=":468_12_0" index="0" speed="14.38" length="14.75" width="3.30" shape="1803.82,1017.22 1804.27,1017.15 1809.27,1017.20 1814.21,1017.95 1818.27,1019.34"/>
    </edge>
    <edge id=":468_13" function="internal">
        <lane id=":468_13_0" index="0" speed="7.53" length="12.79" width="3.30" shape="1803.79,1017.23 1804.87,1017.05 1808.09,1018.15 1809.69,1021.15 1809.67,1026.05"/>
    </edge>
    <edge id=":468_9" function="internal">
        <lane id=":468_9_0" index="0" speed="5.80" length="9.28" width="3.30" shape="1806.40,1025.59 1806.41,1022.85 1805.52,1021.17 1803.72,1020.56 1801.02,1021.01"/>
    </edge>
    <edge id=":468_10" function="internal">
        <lane id=":468_10_0" index="0" speed="14.48" length="18.58" width="3.30" shape="1806.40,1025.59 1807.57,1021.45 1809.74,1016.95 1812.52,1012.80 1815.50,1009.70"/>
    </edge>
    <edge id=":468_11" function="internal">
        <lane id=":468_11_0" index="0" speed="7.82" length="16.79" width="3.30" shape="1806.40,1025.59 1807.75,1020.92 1810.18,1018.33 1813.68,1017.80 1818.27,1019.34"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" speed="6.93" length="10.32" width="3.30" shape="759.88,1054.36 757.61,1052.21 755.37,1051.18 753.16,1051.29 750.98,1052.53"/>
    </edge>
    <edge id=":47_1" function="internal">
        <lane id=":47_1_0" index="0" speed="7.59" length="16.09" width="3.30" shape="759.88,1054.36 757.41,1050.40 757.14,1047.04 759.08,1044.28 763.22,1042.12"/>
    </edge>
    <edge id=":47_2" function="internal">
        <lane id=":47_2_0" index="0" speed="5.91" length="9.22" width="3.30" shape="764.32,1045.23 761.95,1046.46 760.84,1048.05 760.99,1049.97 762.41,1052.24"/>
    </edge>
    <edge id=":47_3" function="internal">
        <lane id=":47_3_0" index="0" speed="16.00" length="15.28" width="3.30" shape="764.32,1045.23 760.79,1046.62 757.32,1048.30 754.02,1050.27 750.98,1052.53"/>
    </edge>
    <edge id=":47_4" function="internal">
        <lane id=":47_4_0" index="0" speed="16.00" length="16.44" width="3.30" shape="748.86,1049.99 752.07,1047.65 755.72,1045.48 759.53,1043.60 763.22,1042.12"/>
    </edge>
    <edge id=":47_5" function="internal">
        <lane id=":47_5_0" index="0" speed="8.39" length="4.45" width="3.30" shape="748.86,1049.99 752.29,1047.99 752.77,1047.95"/>
    </edge>
    <edge id=":47_6" function="internal">
        <lane id=":47_6_0" index="0" speed="8.39" length="11.17" width="3.30" shape="752.77,1047.95 755.68,1047.70 759.06,1049.11 762.41,1052.24"/>
    </edge>
    <edge id=":480_0" function="internal">
        <lane id=":480_0_0" index="0" speed="6.96" length="10.52" width="3.30" shape="1911.52,1168.93 1909.01,1168.82 1906.99,1169.78 1905.45,1171.79 1904.41,1174.85"/>
    </edge>
    <edge id=":480_1" function="internal">
        <lane id=":480_1_0" index="0" speed="16.00" length="15.42" width="3.30" shape="1911.52,1168.93 1907.77,1168.34 1903.88,1168.20 1899.98,1168.45 1896.20,1169.02"/>
    </edge>
    <edge id=":480_2" function="internal">
        <lane id=":480_2_0" index="0" speed="16.00" length="16.78" width="3.30" shape="1895.57,1165.78 1899.57,1165.21 1903.93,1164.97 1908.29,1165.12 1912.26,1165.71"/>
    </edge>
    <edge id=":480_3" function="internal">
        <lane id=":480_3_0" index="0" speed="7.55" length="5.31" width="3.30" shape="1895.57,1165.78 1900.38,1165.52 1900.83,1165.73"/>
    </edge>
    <edge id=":480_6" function="internal">
        <lane id=":480_6_0" index="0" speed="7.55" length="11.09" width="3.30" shape="1900.83,1165.73 1903.45,1166.95 1904.80,1170.06 1904.41,1174.85"/>
    </edge>
    <edge id=":480_4" function="internal">
        <lane id=":480_4_0" index="0" speed="5.84" length="9.25" width="3.30" shape="1901.19,1174.14 1901.41,1171.43 1900.65,1169.68 1898.91,1168.87 1896.20,1169.02"/>
    </edge>
    <edge id=":480_5" function="internal">
        <lane id=":480_5_0" index="0" speed="8.41" length="15.86" width="3.30" shape="1901.19,1174.14 1902.75,1169.70 1905.12,1166.81 1908.29,1165.48 1912.26,1165.71"/>
    </edge>
    <edge id=":52_0" function="internal">
        <lane id=":52_0_0" index="0" speed="5.79" length="9.70" width="3.30" shape="1115.13,1544.91 1113.39,1542.43 1111.63,1541.51 1109.86,1542.13 1108.07,1544.29"/>
    </edge>
    <edge id=":52_1" function="internal">
        <lane id=":52_1_0" index="0" speed="13.43" length="18.79" width="3.30" shape="1115.13,1544.91 1113.06,1540.14 1112.03,1535.53 1112.05,1531.08 1113.10,1526.79"/>
    </edge>
    <edge id=":52_2" function="internal">
        <lane id=":52_2_0" index="0" speed="7.46" length="17.75" width="3.30" shape="1115.13,1544.91 1113.21,1539.84 1113.73,1536.43 1116.69,1534.66 1122.11,1534.55"/>
    </edge>
    <edge id=":52_3" function="internal">
        <lane id=":52_3_0" index="0" speed="5.64" length="9.46" width="3.30" shape="1121.76,1537.83 1118.87,1537.89 1117.29,1538.83 1117.02,1540.65 1118.04,1543.35"/>
    </edge>
    <edge id=":52_4" function="internal">
        <lane id=":52_4_0" index="0" speed="10.31" length="16.04" width="3.30" shape="1121.76,1537.83 1117.48,1537.87 1113.77,1538.95 1110.63,1541.10 1108.07,1544.29"/>
    </edge>
    <edge id=":52_5" function="internal">
        <lane id=":52_5_0" index="0" speed="8.04" length="17.06" width="3.30" shape="1121.76,1537.83 1116.61,1536.65 1113.45,1534.41 1112.28,1531.13 1113.10,1526.79"/>
    </edge>
    <edge id=":52_6" function="internal">
        <lane id=":52_6_0" index="0" speed="6.50" length="10.71" width="3.30" shape="1116.19,1527.95 1115.76,1530.51 1116.60,1532.47 1118.72,1533.81 1122.11,1534.55"/>
    </edge>
    <edge id=":52_7" function="internal">
        <lane id=":52_7_0" index="0" speed="12.42" length="15.99" width="3.30" shape="1116.19,1527.95 1115.32,1531.55 1115.34,1535.31 1116.25,1539.25 1118.04,1543.35"/>
    </edge>
    <edge id=":52_8" function="internal">
        <lane id=":52_8_0" index="0" speed="16.00" length="18.27" width="3.30" shape="1116.19,1527.95 1114.55,1531.88 1112.45,1536.27 1110.19,1540.59 1108.07,1544.29"/>
    </edge>
    <edge id=":52_9" function="internal">
        <lane id=":52_9_0" index="0" speed="16.00" length="17.64" width="3.30" shape="1105.25,1542.57 1107.34,1538.96 1109.50,1534.83 1111.50,1530.63 1113.10,1526.79"/>
    </edge>
    <edge id=":52_10" function="internal">
        <lane id=":52_10_0" index="0" speed="11.41" length="4.84" width="3.30" shape="1105.25,1542.57 1108.28,1538.79"/>
    </edge>
    <edge id=":52_11" function="internal">
        <lane id=":52_11_0" index="0" speed="7.55" length="4.58" width="3.30" shape="1105.25,1542.57 1108.16,1539.02"/>
    </edge>
    <edge id=":52_12" function="internal">
        <lane id=":52_12_0" index="0" speed="11.41" length="14.94" width="3.30" shape="1108.28,1538.79 1108.42,1538.61 1112.29,1535.95 1116.85,1534.60 1122.11,1534.55"/>
    </edge>
    <edge id=":52_13" function="internal">
        <lane id=":52_13_0" index="0" speed="7.55" length="12.95" width="3.30" shape="1108.16,1539.02 1108.53,1538.57 1111.75,1537.37 1114.92,1538.96 1118.04,1543.35"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" speed="7.06" length="10.78" width="3.30" shape="1393.59,1343.80 1392.28,1341.29 1390.40,1339.81 1387.96,1339.36 1384.95,1339.96"/>
    </edge>
    <edge id=":54_1" function="internal">
        <lane id=":54_1_0" index="0" speed="16.00" length="15.96" width="3.30" shape="1393.59,1343.80 1392.16,1340.18 1390.35,1336.52 1388.28,1333.01 1386.04,1329.81"/>
    </edge>
    <edge id=":54_2" function="internal">
        <lane id=":54_2_0" index="0" speed="7.76" length="15.31" width="3.30" shape="1393.59,1343.80 1392.80,1339.55 1393.67,1336.34 1396.19,1334.16 1400.36,1333.02"/>
    </edge>
    <edge id=":54_3" function="internal">
        <lane id=":54_3_0" index="0" speed="6.15" length="9.15" width="3.30" shape="1400.77,1336.30 1398.27,1336.98 1396.76,1338.28 1396.25,1340.20 1396.72,1342.74"/>
    </edge>
    <edge id=":54_4" function="internal">
        <lane id=":54_4_0" index="0" speed="16.00" length="16.26" width="3.30" shape="1400.77,1336.30 1396.87,1336.90 1392.77,1337.76 1388.72,1338.80 1384.95,1339.96"/>
    </edge>
    <edge id=":54_5" function="internal">
        <lane id=":54_5_0" index="0" speed="11.02" length="4.40" width="3.30" shape="1400.77,1336.30 1396.99,1336.05 1396.40,1335.86"/>
    </edge>
    <edge id=":54_12" function="internal">
        <lane id=":54_12_0" index="0" speed="11.02" length="12.18" width="3.30" shape="1396.40,1335.86 1392.82,1334.68 1388.94,1332.50 1386.04,1329.81"/>
    </edge>
    <edge id=":54_6" function="internal">
        <lane id=":54_6_0" index="0" speed="9.97" length="13.44" width="3.30" shape="1388.66,1327.81 1391.14,1330.42 1393.91,1332.15 1396.99,1333.02 1400.36,1333.02"/>
    </edge>
    <edge id=":54_7" function="internal">
        <lane id=":54_7_0" index="0" speed="16.00" length="17.03" width="3.30" shape="1388.66,1327.81 1390.98,1331.15 1393.23,1334.99 1395.21,1338.97 1396.72,1342.74"/>
    </edge>
    <edge id=":54_8" function="internal">
        <lane id=":54_8_0" index="0" speed="7.62" length="15.93" width="3.30" shape="1388.66,1327.81 1390.91,1331.82 1391.04,1335.18 1389.05,1337.89 1384.95,1339.96"/>
    </edge>
    <edge id=":54_9" function="internal">
        <lane id=":54_9_0" index="0" speed="5.96" length="9.20" width="3.30" shape="1383.89,1336.83 1386.27,1335.64 1387.42,1334.07 1387.34,1332.13 1386.04,1329.81"/>
    </edge>
    <edge id=":54_10" function="internal">
        <lane id=":54_10_0" index="0" speed="16.00" length="16.92" width="3.30" shape="1383.89,1336.83 1387.77,1335.65 1392.04,1334.56 1396.36,1333.65 1400.36,1333.02"/>
    </edge>
    <edge id=":54_11" function="internal">
        <lane id=":54_11_0" index="0" speed="8.29" length="5.04" width="3.30" shape="1383.89,1336.83 1387.57,1336.49 1388.87,1336.85"/>
    </edge>
    <edge id=":54_13" function="internal">
        <lane id=":54_13_0" index="0" speed="8.29" length="10.21" width="3.30" shape="1388.87,1336.85 1391.41,1337.55 1394.70,1339.73 1396.72,1342.74"/>
    </edge>
    <edge id=":548_0" function="internal">
        <lane id=":548_0_0" index="0" speed="6.17" length="8.81" width="3.30" shape="1651.43,1217.95 1648.97,1218.09 1647.16,1217.39 1646.00,1215.83 1645.50,1213.42"/>
    </edge>
    <edge id=":548_1" function="internal">
        <lane id=":548_1_0" index="0" speed="3.96" length="2.94" width="3.30" shape="1648.79,1213.21 1648.96,1214.01 1649.35,1214.53 1649.95,1214.77 1650.77,1214.72"/>
    </edge>
    <edge id=":555_0" function="internal">
        <lane id=":555_0_0" index="0" speed="10.37" length="14.46" width="3.30" shape="335.45,1535.17 333.74,1532.33 331.24,1530.11 327.97,1528.53 323.91,1527.58"/>
    </edge>
    <edge id=":555_1" function="internal">
        <lane id=":555_1_0" index="0" speed="16.00" length="17.68" width="3.30" shape="335.45,1535.17 328.47,1518.92"/>
    </edge>
    <edge id=":555_2" function="internal">
        <lane id=":555_2_0" index="0" speed="7.85" length="4.19" width="3.30" shape="335.45,1535.17 334.40,1531.11"/>
    </edge>
    <edge id=":555_12" function="internal">
        <lane id=":555_12_0" index="0" speed="7.85" length="10.81" width="3.30" shape="334.40,1531.11 334.99,1527.85 337.21,1525.41 341.07,1523.76"/>
    </edge>
    <edge id=":555_3" function="internal">
        <lane id=":555_3_0" index="0" speed="6.27" length="9.14" width="3.30" shape="341.92,1526.95 339.57,1527.95 338.21,1529.44 337.86,1531.43 338.49,1533.90"/>
    </edge>
    <edge id=":555_4" function="internal">
        <lane id=":555_4_0" index="0" speed="16.00" length="18.10" width="3.30" shape="341.92,1526.95 337.76,1527.69 332.96,1528.01 328.13,1527.96 323.91,1527.58"/>
    </edge>
    <edge id=":555_5" function="internal">
        <lane id=":555_5_0" index="0" speed="9.14" length="16.60" width="3.30" shape="341.92,1526.95 338.24,1526.87 334.32,1525.17 330.83,1522.36 328.47,1518.92"/>
    </edge>
    <edge id=":555_6" function="internal">
        <lane id=":555_6_0" index="0" speed="8.01" length="12.54" width="3.30" shape="331.50,1517.59 333.38,1520.91 335.60,1523.04 338.16,1523.99 341.07,1523.76"/>
    </edge>
    <edge id=":555_7" function="internal">
        <lane id=":555_7_0" index="0" speed="16.00" length="17.74" width="3.30" shape="331.50,1517.59 338.49,1533.90"/>
    </edge>
    <edge id=":555_8" function="internal">
        <lane id=":555_8_0" index="0" speed="7.47" length="5.26" width="3.30" shape="331.50,1517.59 332.96,1522.65"/>
    </edge>
    <edge id=":555_13" function="internal">
        <lane id=":555_13_0" index="0" speed="7.47" length="12.14" width="3.30" shape="332.96,1522.65 332.19,1526.00 329.17,1527.64 323.91,1527.58"/>
    </edge>
    <edge id=":555_9" function="internal">
        <lane id=":555_9_0" index="0" speed="5.68" length="9.40" width="3.30" shape="324.38,1524.31 327.22,1524.35 328.85,1523.46 329.27,1521.65 328.47,1518.92"/>
    </edge>
    <edge id=":555_10" function="internal">
        <lane id=":555_10_0" index="0" speed="16.00" length="16.79" width="3.30" shape="324.38,1524.31 328.39,1524.71 332.77,1524.78 337.12,1524.49 341.07,1523.76"/>
    </edge>
    <edge id=":555_11" function="internal">
        <lane id=":555_11_0" index="0" speed="11.39" length="17.56" width="3.30" shape="324.38,1524.31 328.61,1525.57 332.82,1527.89 336.34,1530.81 338.49,1533.90"/>
    </edge>
    <edge id=":559_0" function="internal">
        <lane id=":559_0_0" index="0" speed="6.59" length="7.90" width="3.30" shape="1067.32,702.92 1066.63,700.92 1065.47,699.49 1063.85,698.64 1061.75,698.37"/>
    </edge>
    <edge id=":559_1" function="internal">
        <lane id=":559_1_0" index="0" speed="10.90" length="11.73" width="3.30" shape="1067.32,702.92 1066.95,699.74 1067.17,696.81 1067.97,694.13 1069.36,691.70"/>
    </edge>
    <edge id=":559_2" function="internal">
        <lane id=":559_2_0" index="0" speed="9.61" length="9.00" width="3.30" shape="1072.03,693.65 1071.00,695.47 1070.41,697.52 1070.26,699.79 1070.56,702.27"/>
    </edge>
    <edge id=":559_3" function="internal">
        <lane id=":559_3_0" index="0" speed="10.01" length="2.81" width="3.30" shape="1072.03,693.65 1070.10,695.70"/>
    </edge>
    <edge id=":559_6" function="internal">
        <lane id=":559_6_0" index="0" speed="10.01" length="8.92" width="3.30" shape="1070.10,695.70 1067.75,697.17 1064.96,698.06 1061.75,698.37"/>
    </edge>
    <edge id=":559_4" function="internal">
        <lane id=":559_4_0" index="0" speed="8.66" length="8.65" width="3.30" shape="1061.74,695.07 1064.16,694.85 1066.24,694.21 1067.97,693.17 1069.36,691.70"/>
    </edge>
    <edge id=":559_5" function="internal">
        <lane id=":559_5_0" index="0" speed="8.13" length="12.51" width="3.30" shape="1061.74,695.07 1065.06,695.51 1067.63,696.85 1069.47,699.11 1070.56,702.27"/>
    </edge>
    <edge id=":563_0" function="internal">
        <lane id=":563_0_0" index="0" speed="5.87" length="9.24" width="3.30" shape="759.81,482.55 758.31,480.30 756.62,479.39 754.75,479.81 752.69,481.56"/>
    </edge>
    <edge id=":563_1" function="internal">
        <lane id=":563_1_0" index="0" speed="16.00" length="16.18" width="3.30" shape="759.81,482.55 757.98,479.06 755.84,475.50 753.49,472.08 751.04,469.00"/>
    </edge>
    <edge id=":563_2" function="internal">
        <lane id=":563_2_0" index="0" speed="10.19" length="16.40" width="3.30" shape="759.81,482.55 758.71,478.66 758.63,474.25 759.51,470.07 761.27,466.84"/>
    </edge>
    <edge id=":563_3" function="internal">
        <lane id=":563_3_0" index="0" speed="9.09" length="12.91" width="3.30" shape="763.76,469.01 762.05,471.66 761.31,474.55 761.56,477.70 762.78,481.11"/>
    </edge>
    <edge id=":563_4" function="internal">
        <lane id=":563_4_0" index="0" speed="16.00" length="16.73" width="3.30" shape="763.76,469.01 752.69,481.56"/>
    </edge>
    <edge id=":563_5" function="internal">
        <lane id=":563_5_0" index="0" speed="7.85" length="4.37" width="3.30" shape="763.76,469.01 760.58,471.74 760.40,471.79"/>
    </edge>
    <edge id=":563_12" function="internal">
        <lane id=":563_12_0" index="0" speed="7.85" length="10.63" width="3.30" shape="760.40,471.79 757.40,472.65 754.22,471.74 751.04,469.00"/>
    </edge>
    <edge id=":563_6" function="internal">
        <lane id=":563_6_0" index="0" speed="6.27" length="9.14" width="3.30" shape="753.53,466.84 755.46,468.50 757.40,469.06 759.34,468.50 761.27,466.84"/>
    </edge>
    <edge id=":563_7" function="internal">
        <lane id=":563_7_0" index="0" speed="16.00" length="17.05" width="3.30" shape="753.53,466.84 756.05,470.02 758.57,473.70 760.88,477.51 762.78,481.11"/>
    </edge>
    <edge id=":563_8" function="internal">
        <lane id=":563_8_0" index="0" speed="8.82" length="15.72" width="3.30" shape="753.53,466.84 755.13,470.09 755.47,474.13 754.63,478.20 752.69,481.56"/>
    </edge>
    <edge id=":563_9" function="internal">
        <lane id=":563_9_0" index="0" speed="7.63" length="11.54" width="3.30" shape="750.23,479.37 752.14,476.63 752.92,473.98 752.55,471.44 751.04,469.00"/>
    </edge>
    <edge id=":563_10" function="internal">
        <lane id=":563_10_0" index="0" speed="16.00" length="16.71" width="3.30" shape="750.23,479.37 761.27,466.84"/>
    </edge>
    <edge id=":563_11" function="internal">
        <lane id=":563_11_0" index="0" speed="7.56" length="4.76" width="3.30" shape="750.23,479.37 753.85,476.28"/>
    </edge>
    <edge id=":563_13" function="internal">
        <lane id=":563_13_0" index="0" speed="7.56" length="11.53" width="3.30" shape="753.85,476.28 757.15,475.54 760.13,477.15 762.78,481.11"/>
    </edge>
    <edge id=":589_0" function="internal">
        <lane id=":589_0_0" index="0" speed="16.00" length="13.01" width="3.30" shape="420.19,1712.11 417.46,1714.22 415.16,1716.27 413.15,1718.57 411.28,1721.44"/>
    </edge>
    <edge id=":589_1" function="internal">
        <lane id=":589_1_0" index="0" speed="7.70" length="4.25" width="3.30" shape="420.19,1712.11 416.47,1714.15"/>
    </edge>
    <edge id=":589_6" function="internal">
        <lane id=":589_6_0" index="0" speed="7.70" length="11.27" width="3.30" shape="416.47,1714.15 416.32,1714.24 412.98,1714.39 410.18,1712.56 407.91,1708.77"/>
    </edge>
    <edge id=":589_2" function="internal">
        <lane id=":589_2_0" index="0" speed="6.08" length="9.17" width="3.30" shape="410.96,1707.50 412.30,1709.74 413.95,1710.82 415.92,1710.73 418.21,1709.47"/>
    </edge>
    <edge id=":589_3" function="internal">
        <lane id=":589_3_0" index="0" speed="11.27" length="14.43" width="3.30" shape="410.96,1707.50 412.29,1711.50 412.78,1715.16 412.45,1718.47 411.28,1721.44"/>
    </edge>
    <edge id=":589_4" function="internal">
        <lane id=":589_4_0" index="0" speed="10.07" length="11.43" width="3.30" shape="408.41,1719.81 409.27,1717.55 409.47,1714.96 409.02,1712.03 407.91,1708.77"/>
    </edge>
    <edge id=":589_5" function="internal">
        <lane id=":589_5_0" index="0" speed="16.00" length="14.35" width="3.30" shape="408.41,1719.81 410.42,1716.78 412.73,1714.14 415.34,1711.74 418.21,1709.47"/>
    </edge>
    <edge id=":599_0" function="internal">
        <lane id=":599_0_0" index="0" speed="5.56" length="9.68" width="3.30" shape="172.96,1515.56 172.05,1512.66 170.72,1511.45 168.98,1511.90 166.82,1514.04"/>
    </edge>
    <edge id=":599_1" function="internal">
        <lane id=":599_1_0" index="0" speed="11.10" length="16.56" width="3.30" shape="172.96,1515.56 171.67,1510.97 169.69,1507.31 167.04,1504.56 163.70,1502.74"/>
    </edge>
    <edge id=":599_2" function="internal">
        <lane id=":599_2_0" index="0" speed="16.00" length="22.14" width="3.30" shape="172.96,1515.56 172.24,1510.75 171.54,1504.58 171.00,1498.40 170.78,1493.54"/>
    </edge>
    <edge id=":599_3" function="internal">
        <lane id=":599_3_0" index="0" speed="12.38" length="6.48" width="3.30" shape="172.96,1515.56 172.60,1509.82 172.76,1509.11"/>
    </edge>
    <edge id=":599_4" function="internal">
        <lane id=":599_4_0" index="0" speed="8.49" length="5.69" width="3.30" shape="172.96,1515.56 172.73,1509.87"/>
    </edge>
    <edge id=":599_30" function="internal">
        <lane id=":599_30_0" index="0" speed="12.38" length="16.02" width="3.30" shape="172.76,1509.11 173.77,1504.60 176.48,1499.89 180.73,1495.71"/>
    </edge>
    <edge id=":599_31" function="internal">
        <lane id=":599_31_0" index="0" speed="8.49" length="14.42" width="3.30" shape="172.73,1509.87 174.56,1506.10 178.43,1504.23 184.36,1504.27"/>
    </edge>
    <edge id=":599_5" function="internal">
        <lane id=":599_5_0" index="0" speed="7.03" length="13.38" width="3.30" shape="183.89,1507.54 179.91,1507.50 177.30,1508.72 176.07,1511.20 176.21,1514.95"/>
    </edge>
    <edge id=":599_6" function="internal">
        <lane id=":599_6_0" index="0" speed="11.82" length="19.17" width="3.30" shape="183.89,1507.54 178.82,1507.37 174.28,1508.40 170.28,1510.62 166.82,1514.04"/>
    </edge>
    <edge id=":599_7" function="internal">
        <lane id=":599_7_0" index="0" speed="16.00" length="20.78" width="3.30" shape="183.89,1507.54 179.31,1506.73 173.70,1505.52 168.14,1504.12 163.70,1502.74"/>
    </edge>
    <edge id=":599_8" function="internal">
        <lane id=":599_8_0" index="0" speed="10.25" length="21.22" width="3.30" shape="183.89,1507.54 178.19,1505.96 174.10,1503.11 171.63,1498.96 170.78,1493.54"/>
    </edge>
    <edge id=":599_9" function="internal">
        <lane id=":599_9_0" index="0" speed="7.50" length="19.49" width="3.30" shape="183.89,1507.54 177.90,1505.97 175.38,1503.47 176.32,1500.05 180.73,1495.71"/>
    </edge>
    <edge id=":599_10" function="internal">
        <lane id=":599_10_0" index="0" speed="5.53" length="9.82" width="3.30" shape="182.77,1498.31 180.54,1500.50 180.07,1502.22 181.34,1503.48 184.36,1504.27"/>
    </edge>
    <edge id=":599_11" function="internal">
        <lane id=":599_11_0" index="0" speed="11.37" length="18.88" width="3.30" shape="182.77,1498.31 179.19,1501.83 176.90,1505.77 175.91,1510.15 176.21,1514.95"/>
    </edge>
    <edge id=":599_12" function="internal">
        <lane id=":599_12_0" index="0" speed="16.00" length="22.43" width="3.30" shape="182.77,1498.31 179.05,1501.51 174.48,1505.86 170.07,1510.37 166.82,1514.04"/>
    </edge>
    <edge id=":599_13" function="internal">
        <lane id=":599_13_0" index="0" speed="12.38" length="20.47" width="3.30" shape="182.77,1498.31 177.84,1501.51 173.01,1503.31 168.30,1503.72 163.70,1502.74"/>
    </edge>
    <edge id=":599_14" function="internal">
        <lane id=":599_14_0" index="0" speed="7.59" length="18.96" width="3.30" shape="182.77,1498.31 177.56,1501.50 173.82,1501.77 171.56,1499.11 170.78,1493.54"/>
    </edge>
    <edge id=":599_15" function="internal">
        <lane id=":599_15_0" index="0" speed="5.76" length="10.25" width="3.30" shape="174.08,1493.52 174.51,1496.41 175.77,1497.74 177.84,1497.51 180.73,1495.71"/>
    </edge>
    <edge id=":599_16" function="internal">
        <lane id=":599_16_0" index="0" speed="9.09" length="16.45" width="3.30" shape="174.08,1493.52 174.75,1497.67 176.68,1500.85 179.89,1503.05 184.36,1504.27"/>
    </edge>
    <edge id=":599_17" function="internal">
        <lane id=":599_17_0" index="0" speed="16.00" length="21.55" width="3.30" shape="174.08,1493.52 174.30,1498.28 174.81,1504.26 175.49,1510.23 176.21,1514.95"/>
    </edge>
    <edge id=":599_18" function="internal">
        <lane id=":599_18_0" index="0" speed="16.00" length="4.07" width="3.30" shape="174.08,1493.52 173.50,1497.55"/>
    </edge>
    <edge id=":599_19" function="internal">
        <lane id=":599_19_0" index="0" speed="7.89" length="4.82" width="3.30" shape="174.08,1493.52 173.54,1498.31"/>
    </edge>
    <edge id=":599_32" function="internal">
        <lane id=":599_32_0" index="0" speed="16.00" length="17.90" width="3.30" shape="173.50,1497.55 173.40,1498.28 171.63,1504.19 169.27,1509.89 166.82,1514.04"/>
    </edge>
    <edge id=":599_33" function="internal">
        <lane id=":599_33_0" index="0" speed="7.89" length="12.73" width="3.30" shape="173.54,1498.31 173.46,1499.01 171.53,1502.37 168.27,1503.62 163.70,1502.74"/>
    </edge>
    <edge id=":599_20" function="internal">
        <lane id=":599_20_0" index="0" speed="6.30" length="10.68" width="3.30" shape="164.85,1499.64 167.46,1500.09 169.32,1499.23 170.43,1497.04 170.78,1493.54"/>
    </edge>
    <edge id=":599_21" function="internal">
        <lane id=":599_21_0" index="0" speed="11.35" length="17.10" width="3.30" shape="164.85,1499.64 168.60,1500.42 172.50,1500.02 176.55,1498.45 180.73,1495.71"/>
    </edge>
    <edge id=":599_22" function="internal">
        <lane id=":599_22_0" index="0" speed="16.00" length="20.08" width="3.30" shape="164.85,1499.64 169.18,1501.00 174.50,1502.34 179.88,1503.49 184.36,1504.27"/>
    </edge>
    <edge id=":599_23" function="internal">
        <lane id=":599_23_0" index="0" speed="12.15" length="19.96" width="3.30" shape="164.85,1499.64 168.97,1501.86 172.24,1505.16 174.65,1509.52 176.21,1514.95"/>
    </edge>
    <edge id=":599_24" function="internal">
        <lane id=":599_24_0" index="0" speed="8.10" length="18.03" width="3.30" shape="164.85,1499.64 168.86,1501.98 170.52,1505.16 169.84,1509.18 166.82,1514.04"/>
    </edge>
    <edge id=":599_25" function="internal">
        <lane id=":599_25_0" index="0" speed="6.56" length="11.39" width="3.30" shape="164.24,1511.99 166.29,1508.79 166.88,1506.18 166.02,1504.16 163.70,1502.74"/>
    </edge>
    <edge id=":599_26" function="internal">
        <lane id=":599_26_0" index="0" speed="16.00" length="19.79" width="3.30" shape="164.24,1511.99 166.58,1508.16 168.69,1503.17 170.21,1497.98 170.78,1493.54"/>
    </edge>
    <edge id=":599_27" function="internal">
        <lane id=":599_27_0" index="0" speed="16.00" length="23.20" width="3.30" shape="164.24,1511.99 167.57,1508.23 172.18,1503.54 176.93,1499.00 180.73,1495.71"/>
    </edge>
    <edge id=":599_28" function="internal">
        <lane id=":599_28_0" index="0" speed="12.81" length="22.62" width="3.30" shape="164.24,1511.99 168.33,1507.94 173.05,1505.30 178.39,1504.08 184.36,1504.27"/>
    </edge>
    <edge id=":599_29" function="internal">
        <lane id=":599_29_0" index="0" speed="7.47" length="18.86" width="3.30" shape="164.24,1511.99 168.44,1507.82 171.84,1506.93 174.43,1509.30 176.21,1514.95"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="11.50" length="14.56" width="3.30" shape="1166.72,1413.44 1162.71,1415.11 1159.54,1417.13 1157.20,1419.51 1155.70,1422.25"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="14.19" length="18.34" width="3.30" shape="1166.72,1413.44 1162.53,1414.37 1157.61,1414.69 1152.73,1414.30 1148.68,1413.11"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="7.47" length="17.60" width="3.30" shape="1166.72,1413.44 1161.47,1414.48 1158.19,1413.41 1156.89,1410.21 1157.57,1404.90"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="5.66" length="9.43" width="3.30" shape="1160.76,1405.74 1160.40,1408.58 1161.10,1410.29 1162.85,1410.87 1165.66,1410.31"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="16.00" length="17.28" width="3.30" shape="1160.76,1405.74 1159.68,1409.70 1158.41,1414.05 1157.05,1418.37 1155.70,1422.25"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="8.15" length="5.55" width="3.30" shape="1160.76,1405.74 1158.86,1410.59 1158.63,1410.83"/>
    </edge>
    <edge id=":6_12" function="internal">
        <lane id=":6_12_0" index="0" speed="8.15" length="11.36" width="3.30" shape="1158.63,1410.83 1156.21,1413.44 1152.81,1414.28 1148.68,1413.11"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" speed="6.64" length="10.82" width="3.30" shape="1150.11,1410.14 1152.60,1410.79 1154.68,1410.13 1156.33,1408.17 1157.57,1404.90"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" speed="13.23" length="15.88" width="3.30" shape="1150.11,1410.14 1153.77,1411.31 1157.80,1411.64 1161.87,1411.26 1165.66,1410.31"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" speed="8.48" length="14.91" width="3.30" shape="1150.11,1410.14 1153.67,1412.45 1155.79,1415.23 1156.47,1418.50 1155.70,1422.25"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" speed="7.03" length="9.94" width="3.30" shape="1152.61,1421.09 1153.08,1418.66 1152.59,1416.52 1151.12,1414.67 1148.68,1413.11"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" speed="16.00" length="16.94" width="3.30" shape="1152.61,1421.09 1153.94,1417.27 1155.27,1413.05 1156.51,1408.81 1157.57,1404.90"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" speed="12.50" length="4.16" width="3.30" shape="1152.61,1421.09 1154.50,1418.11 1154.95,1417.67"/>
    </edge>
    <edge id=":6_13" function="internal">
        <lane id=":6_13_0" index="0" speed="12.50" length="13.11" width="3.30" shape="1154.95,1417.67 1157.71,1414.99 1161.64,1412.22 1165.66,1410.31"/>
    </edge>
    <edge id=":603_0" function="internal">
        <lane id=":603_0_0" index="0" speed="3.97" length="3.18" width="3.30" shape="285.40,1420.65 284.92,1419.88 284.34,1419.52 283.66,1419.56 282.87,1420.01"/>
    </edge>
    <edge id=":603_1" function="internal">
        <lane id=":603_1_0" index="0" speed="6.18" length="9.55" width="3.30" shape="280.84,1417.41 283.20,1416.06 285.25,1415.93 286.99,1417.01 288.42,1419.32"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" speed="6.67" length="4.06" width="3.30" shape="852.49,890.51 851.86,889.69 851.43,888.79 851.20,887.83 851.18,886.79"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" speed="4.23" length="1.35" width="3.30" shape="854.47,887.02 854.48,887.36 854.55,887.69 854.70,887.98 854.91,888.26"/>
    </edge>
    <edge id=":611_0" function="internal">
        <lane id=":611_0_0" index="0" speed="13.68" length="11.88" width="3.30" shape="1206.33,514.28 1203.35,515.54 1201.19,517.07 1199.37,519.07 1197.40,521.71"/>
    </edge>
    <edge id=":611_1" function="internal">
        <lane id=":611_1_0" index="0" speed="12.01" length="3.18" width="3.30" shape="1206.33,514.28 1203.32,514.88 1203.21,514.87"/>
    </edge>
    <edge id=":611_6" function="internal">
        <lane id=":611_6_0" index="0" speed="12.01" length="10.67" width="3.30" shape="1203.21,514.87 1200.09,514.74 1196.65,513.85 1193.00,512.23"/>
    </edge>
    <edge id=":611_2" function="internal">
        <lane id=":611_2_0" index="0" speed="10.83" length="11.19" width="3.30" shape="1194.54,509.32 1197.57,510.68 1200.37,511.43 1202.94,511.59 1205.29,511.15"/>
    </edge>
    <edge id=":611_3" function="internal">
        <lane id=":611_3_0" index="0" speed="7.84" length="15.04" width="3.30" shape="1194.54,509.32 1197.94,511.79 1199.55,514.68 1199.37,517.99 1197.40,521.71"/>
    </edge>
    <edge id=":611_4" function="internal">
        <lane id=":611_4_0" index="0" speed="6.25" length="9.14" width="3.30" shape="1194.74,519.77 1195.93,517.51 1196.04,515.50 1195.06,513.74 1193.00,512.23"/>
    </edge>
    <edge id=":611_5" function="internal">
        <lane id=":611_5_0" index="0" speed="14.75" length="13.86" width="3.30" shape="1194.74,519.77 1196.96,516.94 1199.34,514.54 1202.05,512.59 1205.29,511.15"/>
    </edge>
    <edge id=":617_0" function="internal">
        <lane id=":617_0_0" index="0" speed="6.09" length="9.17" width="3.30" shape="917.20,302.50 915.42,300.60 913.57,299.89 911.66,300.39 909.68,302.09"/>
    </edge>
    <edge id=":617_1" function="internal">
        <lane id=":617_1_0" index="0" speed="16.00" length="15.41" width="3.30" shape="917.20,302.50 908.38,289.86"/>
    </edge>
    <edge id=":617_2" function="internal">
        <lane id=":617_2_0" index="0" speed="8.18" length="4.62" width="3.30" shape="917.20,302.50 915.19,298.63 915.17,298.37"/>
    </edge>
    <edge id=":617_12" function="internal">
        <lane id=":617_12_0" index="0" speed="8.18" length="10.59" width="3.30" shape="915.17,298.37 914.85,295.16 916.18,292.08 919.17,289.40"/>
    </edge>
    <edge id=":617_3" function="internal">
        <lane id=":617_3_0" index="0" speed="6.67" length="9.76" width="3.30" shape="920.96,292.16 919.10,293.86 918.31,295.83 918.58,298.08 919.91,300.61"/>
    </edge>
    <edge id=":617_4" function="internal">
        <lane id=":617_4_0" index="0" speed="16.00" length="15.07" width="3.30" shape="920.96,292.16 917.90,294.34 914.99,296.74 912.25,299.33 909.68,302.09"/>
    </edge>
    <edge id=":617_5" function="internal">
        <lane id=":617_5_0" index="0" speed="8.18" length="14.48" width="3.30" shape="920.96,292.16 917.34,293.86 914.04,294.04 911.05,292.71 908.38,289.86"/>
    </edge>
    <edge id=":617_6" function="internal">
        <lane id=":617_6_0" index="0" speed="6.67" length="9.29" width="3.30" shape="911.09,287.97 912.79,289.79 914.71,290.63 916.83,290.50 919.17,289.40"/>
    </edge>
    <edge id=":617_7" function="internal">
        <lane id=":617_7_0" index="0" speed="16.00" length="15.41" width="3.30" shape="911.09,287.97 919.91,300.61"/>
    </edge>
    <edge id=":617_8" function="internal">
        <lane id=":617_8_0" index="0" speed="9.18" length="4.15" width="3.30" shape="911.09,287.97 912.82,291.47 912.84,291.72"/>
    </edge>
    <edge id=":617_13" function="internal">
        <lane id=":617_13_0" index="0" speed="9.18" length="11.29" width="3.30" shape="912.84,291.72 913.16,294.98 912.12,298.53 909.68,302.09"/>
    </edge>
    <edge id=":617_9" function="internal">
        <lane id=":617_9_0" index="0" speed="7.84" length="11.02" width="3.30" shape="907.20,299.92 908.98,297.34 909.77,294.80 909.57,292.31 908.38,289.86"/>
    </edge>
    <edge id=":617_10" function="internal">
        <lane id=":617_10_0" index="0" speed="16.00" length="15.98" width="3.30" shape="907.20,299.92 909.87,297.07 912.84,294.27 915.99,291.66 919.17,289.40"/>
    </edge>
    <edge id=":617_11" function="internal">
        <lane id=":617_11_0" index="0" speed="7.71" length="15.49" width="3.30" shape="907.20,299.92 910.54,297.05 913.77,296.21 916.90,297.39 919.91,300.61"/>
    </edge>
    <edge id=":644_0" function="internal">
        <lane id=":644_0_0" index="0" speed="5.56" length="9.67" width="3.30" shape="350.40,1845.04 348.32,1842.83 346.59,1842.31 345.21,1843.47 344.18,1846.32"/>
    </edge>
    <edge id=":644_1" function="internal">
        <lane id=":644_1_0" index="0" speed="16.00" length="19.97" width="3.30" shape="350.40,1845.04 338.28,1829.16"/>
    </edge>
    <edge id=":644_2" function="internal">
        <lane id=":644_2_0" index="0" speed="11.15" length="5.81" width="3.30" shape="350.40,1845.04 348.16,1840.68 347.95,1839.80"/>
    </edge>
    <edge id=":644_12" function="internal">
        <lane id=":644_12_0" index="0" speed="11.15" length="13.54" width="3.30" shape="347.95,1839.80 346.94,1835.57 346.87,1830.56 348.05,1826.54"/>
    </edge>
    <edge id=":644_3" function="internal">
        <lane id=":644_3_0" index="0" speed="10.17" length="15.98" width="3.30" shape="350.92,1828.16 349.61,1831.65 349.53,1835.30 350.68,1839.11 353.05,1843.08"/>
    </edge>
    <edge id=":644_4" function="internal">
        <lane id=":644_4_0" index="0" speed="16.00" length="19.41" width="3.30" shape="350.92,1828.16 348.99,1832.15 347.05,1837.05 345.37,1842.04 344.18,1846.32"/>
    </edge>
    <edge id=":644_5" function="internal">
        <lane id=":644_5_0" index="0" speed="7.57" length="16.24" width="3.30" shape="350.92,1828.16 348.04,1831.92 344.97,1833.34 341.72,1832.42 338.28,1829.16"/>
    </edge>
    <edge id=":644_6" function="internal">
        <lane id=":644_6_0" index="0" speed="5.88" length="9.23" width="3.30" shape="340.86,1827.10 342.82,1828.96 344.67,1829.48 346.41,1828.68 348.05,1826.54"/>
    </edge>
    <edge id=":644_7" function="internal">
        <lane id=":644_7_0" index="0" speed="16.00" length="20.10" width="3.30" shape="340.86,1827.10 353.05,1843.08"/>
    </edge>
    <edge id=":644_8" function="internal">
        <lane id=":644_8_0" index="0" speed="13.25" length="5.41" width="3.30" shape="340.86,1827.10 342.84,1830.89 343.13,1831.99"/>
    </edge>
    <edge id=":644_13" function="internal">
        <lane id=":644_13_0" index="0" speed="13.25" length="14.50" width="3.30" shape="343.13,1831.99 344.16,1835.95 344.66,1841.40 344.18,1846.32"/>
    </edge>
    <edge id=":644_9" function="internal">
        <lane id=":644_9_0" index="0" speed="12.34" length="17.20" width="3.30" shape="340.96,1845.57 341.68,1840.76 341.47,1836.43 340.34,1832.56 338.28,1829.16"/>
    </edge>
    <edge id=":644_10" function="internal">
        <lane id=":644_10_0" index="0" speed="16.00" length="20.35" width="3.30" shape="340.96,1845.57 342.21,1841.15 344.01,1835.86 346.06,1830.66 348.05,1826.54"/>
    </edge>
    <edge id=":644_11" function="internal">
        <lane id=":644_11_0" index="0" speed="7.47" length="18.79" width="3.30" shape="340.96,1845.57 342.98,1840.04 345.66,1837.78 349.02,1838.79 353.05,1843.08"/>
    </edge>
    <edge id=":649_0" function="internal">
        <lane id=":649_0_0" index="0" speed="3.96" length="2.95" width="3.30" shape="49.65,1460.45 48.84,1460.27 48.21,1460.42 47.75,1460.88 47.46,1461.65"/>
    </edge>
    <edge id=":649_1" function="internal">
        <lane id=":649_1_0" index="0" speed="6.17" length="8.85" width="3.30" shape="44.24,1460.96 45.10,1458.64 46.48,1457.26 48.38,1456.83 50.80,1457.35"/>
    </edge>
    <edge id=":65_0" function="internal">
        <lane id=":65_0_0" index="0" speed="6.33" length="5.63" width="3.30" shape="1101.91,860.21 1102.02,861.68 1101.74,862.99 1101.06,864.15 1099.99,865.16"/>
    </edge>
    <edge id=":65_1" function="internal">
        <lane id=":65_1_0" index="0" speed="4.05" length="1.88" width="3.30" shape="1098.04,862.50 1098.39,862.17 1098.62,861.78 1098.71,861.34 1098.68,860.86"/>
    </edge>
    <edge id=":651_0" function="internal">
        <lane id=":651_0_0" index="0" speed="5.57" length="9.63" width="3.30" shape="206.36,1663.46 204.22,1661.36 202.47,1660.90 201.10,1662.09 200.13,1664.93"/>
    </edge>
    <edge id=":651_1" function="internal">
        <lane id=":651_1_0" index="0" speed="11.18" length="16.27" width="3.30" shape="206.36,1663.46 203.13,1660.06 199.74,1657.75 196.19,1656.52 192.47,1656.38"/>
    </edge>
    <edge id=":651_2" function="internal">
        <lane id=":651_2_0" index="0" speed="16.00" length="18.96" width="3.30" shape="206.36,1663.46 203.83,1659.89 201.24,1655.46 199.06,1650.84 197.77,1646.69"/>
    </edge>
    <edge id=":651_3" function="internal">
        <lane id=":651_3_0" index="0" speed="16.00" length="17.38" width="3.30" shape="201.01,1646.08 202.20,1650.00 204.16,1654.12 206.52,1658.06 208.94,1661.41"/>
    </edge>
    <edge id=":651_4" function="internal">
        <lane id=":651_4_0" index="0" speed="16.00" length="18.95" width="3.30" shape="201.01,1646.08 201.41,1650.41 201.31,1655.52 200.84,1660.62 200.13,1664.93"/>
    </edge>
    <edge id=":651_5" function="internal">
        <lane id=":651_5_0" index="0" speed="8.13" length="4.88" width="3.30" shape="201.01,1646.08 201.13,1650.18 200.81,1650.89"/>
    </edge>
    <edge id=":651_12" function="internal">
        <lane id=":651_12_0" index="0" speed="8.13" length="10.66" width="3.30" shape="200.81,1650.89 199.75,1653.26 196.86,1655.33 192.47,1656.38"/>
    </edge>
    <edge id=":651_6" function="internal">
        <lane id=":651_6_0" index="0" speed="6.61" length="9.90" width="3.30" shape="192.12,1653.10 195.00,1652.43 196.90,1651.14 197.82,1649.23 197.77,1646.69"/>
    </edge>
    <edge id=":651_7" function="internal">
        <lane id=":651_7_0" index="0" speed="12.23" length="19.59" width="3.30" shape="192.12,1653.10 196.70,1653.24 201.03,1654.68 205.11,1657.40 208.94,1661.41"/>
    </edge>
    <edge id=":651_8" function="internal">
        <lane id=":651_8_0" index="0" speed="8.03" length="17.71" width="3.30" shape="192.12,1653.10 196.66,1653.41 199.51,1655.48 200.66,1659.33 200.13,1664.93"/>
    </edge>
    <edge id=":651_9" function="internal">
        <lane id=":651_9_0" index="0" speed="6.49" length="11.08" width="3.30" shape="196.90,1664.25 197.30,1660.56 196.70,1658.02 195.09,1656.62 192.47,1656.38"/>
    </edge>
    <edge id=":651_10" function="internal">
        <lane id=":651_10_0" index="0" speed="16.00" length="17.66" width="3.30" shape="196.90,1664.25 197.61,1660.13 198.07,1655.48 198.17,1650.82 197.77,1646.69"/>
    </edge>
    <edge id=":651_11" function="internal">
        <lane id=":651_11_0" index="0" speed="7.47" length="4.50" width="3.30" shape="196.90,1664.25 198.36,1659.99"/>
    </edge>
    <edge id=":651_13" function="internal">
        <lane id=":651_13_0" index="0" speed="7.47" length="14.12" width="3.30" shape="198.36,1659.99 198.78,1658.75 201.42,1656.45 204.80,1657.33 208.94,1661.41"/>
    </edge>
    <edge id=":692_0" function="internal">
        <lane id=":692_0_0" index="0" speed="6.30" length="9.78" width="3.30" shape="1320.07,481.02 1317.49,480.69 1315.59,481.43 1314.35,483.25 1313.78,486.13"/>
    </edge>
    <edge id=":692_1" function="internal">
        <lane id=":692_1_0" index="0" speed="15.75" length="15.48" width="3.30" shape="1320.07,481.02 1316.33,480.27 1312.42,480.13 1308.52,480.56 1304.80,481.50"/>
    </edge>
    <edge id=":692_2" function="internal">
        <lane id=":692_2_0" index="0" speed="16.00" length="17.45" width="3.30" shape="1303.76,478.37 1307.78,477.42 1312.37,476.98 1316.96,477.11 1321.01,477.86"/>
    </edge>
    <edge id=":692_3" function="internal">
        <lane id=":692_3_0" index="0" speed="7.57" length="5.73" width="3.30" shape="1303.76,478.37 1308.44,477.51 1309.37,477.80"/>
    </edge>
    <edge id=":692_6" function="internal">
        <lane id=":692_6_0" index="0" speed="7.57" length="10.55" width="3.30" shape="1309.37,477.80 1311.67,478.51 1313.45,481.39 1313.78,486.13"/>
    </edge>
    <edge id=":692_4" function="internal">
        <lane id=":692_4_0" index="0" speed="5.87" length="9.24" width="3.30" shape="1310.49,485.91 1310.30,483.21 1309.29,481.58 1307.46,481.01 1304.80,481.50"/>
    </edge>
    <edge id=":692_5" function="internal">
        <lane id=":692_5_0" index="0" speed="7.88" length="16.00" width="3.30" shape="1310.49,485.91 1311.43,481.29 1313.50,478.41 1316.69,477.27 1321.01,477.86"/>
    </edge>
    <edge id=":698_0" function="internal">
        <lane id=":698_0_0" index="0" speed="8.11" length="2.37" width="3.30" shape="989.31,404.67 988.70,404.33 988.31,404.05 987.98,403.69 987.57,403.13"/>
    </edge>
    <edge id=":698_1" function="internal">
        <lane id=":698_1_0" index="0" speed="16.00" length="0.79" width="3.30" shape="990.27,401.24 990.41,401.42 990.52,401.54 990.65,401.64 990.86,401.75"/>
    </edge>
    <edge id=":70_0" function="internal">
        <lane id=":70_0_0" index="0" speed="16.00" length="0.62" width="3.30" shape="1224.43,1548.91 1224.26,1548.83 1224.14,1548.78 1224.02,1548.75 1223.84,1548.73"/>
    </edge>
    <edge id=":70_1" function="internal">
        <lane id=":70_1_0" index="0" speed="9.72" length="1.87" width="3.30" shape="1224.19,1545.45 1224.74,1545.52 1225.11,1545.59 1225.47,1545.74 1225.96,1545.99"/>
    </edge>
    <edge id=":704_0" function="internal">
        <lane id=":704_0_0" index="0" speed="14.55" length="11.70" width="3.30" shape="795.02,127.19 793.10,124.56 791.33,122.62 789.23,121.10 786.32,119.71"/>
    </edge>
    <edge id=":704_1" function="internal">
        <lane id=":704_1_0" index="0" speed="8.08" length="3.89" width="3.30" shape="795.02,127.19 793.27,123.71"/>
    </edge>
    <edge id=":704_6" function="internal">
        <lane id=":704_6_0" index="0" speed="8.08" length="10.34" width="3.30" shape="793.27,123.71 793.03,120.50 794.31,117.53 797.10,114.83"/>
    </edge>
    <edge id=":704_2" function="internal">
        <lane id=":704_2_0" index="0" speed="6.55" length="8.99" width="3.30" shape="799.04,117.50 797.28,119.21 796.47,121.08 796.62,123.11 797.73,125.30"/>
    </edge>
    <edge id=":704_3" function="internal">
        <lane id=":704_3_0" index="0" speed="10.14" length="13.51" width="3.30" shape="799.04,117.50 795.80,119.42 792.59,120.42 789.43,120.52 786.32,119.71"/>
    </edge>
    <edge id=":704_4" function="internal">
        <lane id=":704_4_0" index="0" speed="8.85" length="10.14" width="3.30" shape="787.57,116.65 789.85,117.23 792.20,117.12 794.62,116.32 797.10,114.83"/>
    </edge>
    <edge id=":704_5" function="internal">
        <lane id=":704_5_0" index="0" speed="15.63" length="13.54" width="3.30" shape="787.57,116.65 790.71,118.23 793.31,120.15 795.59,122.49 797.73,125.30"/>
    </edge>
    <edge id=":714_0" function="internal">
        <lane id=":714_0_0" index="0" speed="3.99" length="2.31" width="3.30" shape="1079.88,190.50 1079.40,190.12 1078.89,189.95 1078.35,190.00 1077.80,190.26"/>
    </edge>
    <edge id=":714_1" function="internal">
        <lane id=":714_1_0" index="0" speed="6.21" length="6.92" width="3.30" shape="1076.00,187.50 1077.67,186.71 1079.28,186.56 1080.80,187.06 1082.26,188.21"/>
    </edge>
    <edge id=":72_0" function="internal">
        <lane id=":72_0_0" index="0" speed="7.27" length="12.38" width="3.30" shape="1026.91,1691.12 1023.70,1691.29 1021.40,1692.61 1020.00,1695.09 1019.50,1698.73"/>
    </edge>
    <edge id=":72_1" function="internal">
        <lane id=":72_1_0" index="0" speed="14.93" length="17.38" width="3.30" shape="1026.91,1691.12 1022.81,1691.19 1018.33,1692.07 1014.00,1693.58 1010.35,1695.52"/>
    </edge>
    <edge id=":72_2" function="internal">
        <lane id=":72_2_0" index="0" speed="16.00" length="18.60" width="3.30" shape="1026.91,1691.12 1022.68,1690.31 1017.90,1688.85 1013.27,1686.98 1009.47,1684.96"/>
    </edge>
    <edge id=":72_3" function="internal">
        <lane id=":72_3_0" index="0" speed="7.53" length="16.57" width="3.30" shape="1026.91,1691.12 1022.17,1689.92 1019.67,1687.63 1019.39,1684.24 1021.35,1679.76"/>
    </edge>
    <edge id=":72_4" function="internal">
        <lane id=":72_4_0" index="0" speed="5.81" length="9.27" width="3.30" shape="1024.17,1681.49 1023.07,1683.99 1023.22,1685.89 1024.63,1687.17 1027.28,1687.84"/>
    </edge>
    <edge id=":72_5" function="internal">
        <lane id=":72_5_0" index="0" speed="16.00" length="18.01" width="3.30" shape="1024.17,1681.49 1022.34,1685.28 1020.88,1689.83 1019.89,1694.52 1019.50,1698.73"/>
    </edge>
    <edge id=":72_6" function="internal">
        <lane id=":72_6_0" index="0" speed="16.00" length="19.78" width="3.30" shape="1024.17,1681.49 1021.49,1685.09 1017.84,1689.06 1013.90,1692.76 1010.35,1695.52"/>
    </edge>
    <edge id=":72_7" function="internal">
        <lane id=":72_7_0" index="0" speed="8.72" length="5.97" width="3.30" shape="1024.17,1681.49 1021.12,1685.18 1020.08,1685.73"/>
    </edge>
    <edge id=":72_20" function="internal">
        <lane id=":72_20_0" index="0" speed="8.72" length="11.34" width="3.30" shape="1020.08,1685.73 1017.65,1686.99 1013.77,1686.92 1009.47,1684.96"/>
    </edge>
    <edge id=":72_8" function="internal">
        <lane id=":72_8_0" index="0" speed="7.33" length="11.90" width="3.30" shape="1011.26,1682.18 1014.21,1683.52 1016.87,1683.57 1019.25,1682.31 1021.35,1679.76"/>
    </edge>
    <edge id=":72_9" function="internal">
        <lane id=":72_9_0" index="0" speed="16.00" length="17.10" width="3.30" shape="1011.26,1682.18 1014.84,1684.13 1018.98,1685.82 1023.27,1687.11 1027.28,1687.84"/>
    </edge>
    <edge id=":72_10" function="internal">
        <lane id=":72_10_0" index="0" speed="12.11" length="19.33" width="3.30" shape="1011.26,1682.18 1014.91,1685.24 1017.50,1689.01 1019.03,1693.51 1019.50,1698.73"/>
    </edge>
    <edge id=":72_11" function="internal">
        <lane id=":72_11_0" index="0" speed="7.73" length="17.28" width="3.30" shape="1011.26,1682.18 1014.85,1685.36 1015.89,1688.64 1014.39,1692.03 1010.35,1695.52"/>
    </edge>
    <edge id=":72_12" function="internal">
        <lane id=":72_12_0" index="0" speed="6.08" length="10.14" width="3.30" shape="1008.52,1692.77 1010.99,1690.68 1011.98,1688.68 1011.47,1686.77 1009.47,1684.96"/>
    </edge>
    <edge id=":72_13" function="internal">
        <lane id=":72_13_0" index="0" speed="16.00" length="18.36" width="3.30" shape="1008.52,1692.77 1011.92,1690.17 1015.52,1686.83 1018.83,1683.21 1021.35,1679.76"/>
    </edge>
    <edge id=":72_14" function="internal">
        <lane id=":72_14_0" index="0" speed="15.85" length="3.95" width="3.30" shape="1008.52,1692.77 1012.04,1690.99"/>
    </edge>
    <edge id=":72_15" function="internal">
        <lane id=":72_15_0" index="0" speed="7.46" length="3.79" width="3.30" shape="1008.52,1692.77 1011.92,1691.09"/>
    </edge>
    <edge id=":72_21" function="internal">
        <lane id=":72_21_0" index="0" speed="15.85" length="15.67" width="3.30" shape="1012.04,1690.99 1012.51,1690.75 1017.60,1689.06 1022.84,1687.99 1027.28,1687.84"/>
    </edge>
    <edge id=":72_22" function="internal">
        <lane id=":72_22_0" index="0" speed="7.46" length="13.96" width="3.30" shape="1011.92,1691.09 1013.38,1690.36 1016.83,1690.55 1018.87,1693.34 1019.50,1698.73"/>
    </edge>
    <edge id=":72_16" function="internal">
        <lane id=":72_16_0" index="0" speed="5.64" length="9.46" width="3.30" shape="1016.20,1698.69 1015.87,1695.82 1014.78,1694.34 1012.94,1694.23 1010.35,1695.52"/>
    </edge>
    <edge id=":72_17" function="internal">
        <lane id=":72_17_0" index="0" speed="11.05" length="15.99" width="3.30" shape="1016.20,1698.69 1015.82,1694.33 1014.57,1690.59 1012.45,1687.47 1009.47,1684.96"/>
    </edge>
    <edge id=":72_18" function="internal">
        <lane id=":72_18_0" index="0" speed="16.00" length="19.75" width="3.30" shape="1016.20,1698.69 1016.66,1694.22 1017.82,1688.95 1019.45,1683.82 1021.35,1679.76"/>
    </edge>
    <edge id=":72_19" function="internal">
        <lane id=":72_19_0" index="0" speed="8.67" length="18.10" width="3.30" shape="1016.20,1698.69 1016.94,1693.49 1019.04,1689.94 1022.48,1688.06 1027.28,1687.84"/>
    </edge>
    <edge id=":728_0" function="internal">
        <lane id=":728_0_0" index="0" speed="16.00" length="12.54" width="3.30" shape="2144.53,1215.82 2142.63,1218.59 2141.31,1221.17 2140.34,1223.91 2139.52,1227.18"/>
    </edge>
    <edge id=":728_1" function="internal">
        <lane id=":728_1_0" index="0" speed="9.51" length="3.51" width="3.30" shape="2144.53,1215.82 2142.12,1218.21 2142.03,1218.26"/>
    </edge>
    <edge id=":728_6" function="internal">
        <lane id=":728_6_0" index="0" speed="9.51" length="10.36" width="3.30" shape="2142.03,1218.26 2139.24,1219.66 2135.89,1220.15 2132.06,1219.69"/>
    </edge>
    <edge id=":728_2" function="internal">
        <lane id=":728_2_0" index="0" speed="8.17" length="10.06" width="3.30" shape="2132.80,1216.48 2135.63,1216.83 2138.10,1216.51 2140.18,1215.51 2141.90,1213.83"/>
    </edge>
    <edge id=":728_3" function="internal">
        <lane id=":728_3_0" index="0" speed="8.07" length="14.41" width="3.30" shape="2132.80,1216.48 2136.48,1217.90 2138.83,1220.15 2139.84,1223.25 2139.52,1227.18"/>
    </edge>
    <edge id=":728_4" function="internal">
        <lane id=":728_4_0" index="0" speed="6.54" length="9.10" width="3.30" shape="2136.30,1226.45 2136.50,1223.97 2135.86,1222.01 2134.38,1220.59 2132.06,1219.69"/>
    </edge>
    <edge id=":728_5" function="internal">
        <lane id=":728_5_0" index="0" speed="16.00" length="13.92" width="3.30" shape="2136.30,1226.45 2137.22,1222.98 2138.38,1219.81 2139.91,1216.80 2141.90,1213.83"/>
    </edge>
    <edge id=":744_0" function="internal">
        <lane id=":744_0_0" index="0" speed="16.00" length="15.56" width="3.30" shape="425.65,1932.44 422.40,1934.48 418.96,1936.40 415.44,1938.18 411.95,1939.77"/>
    </edge>
    <edge id=":744_1" function="internal">
        <lane id=":744_1_0" index="0" speed="8.39" length="4.24" width="3.30" shape="425.65,1932.44 422.12,1934.07 421.76,1934.07"/>
    </edge>
    <edge id=":744_6" function="internal">
        <lane id=":744_6_0" index="0" speed="8.39" length="10.84" width="3.30" shape="421.76,1934.07 418.76,1934.11 415.60,1932.57 412.62,1929.44"/>
    </edge>
    <edge id=":744_2" function="internal">
        <lane id=":744_2_0" index="0" speed="6.92" length="9.95" width="3.30" shape="415.28,1927.48 417.28,1929.61 419.37,1930.69 421.55,1930.72 423.82,1929.70"/>
    </edge>
    <edge id=":744_3" function="internal">
        <lane id=":744_3_0" index="0" speed="7.73" length="15.43" width="3.30" shape="415.28,1927.48 417.35,1931.34 417.48,1934.67 415.68,1937.48 411.95,1939.77"/>
    </edge>
    <edge id=":744_4" function="internal">
        <lane id=":744_4_0" index="0" speed="6.11" length="9.16" width="3.30" shape="410.64,1936.74 412.86,1935.38 413.93,1933.71 413.85,1931.73 412.62,1929.44"/>
    </edge>
    <edge id=":744_5" function="internal">
        <lane id=":744_5_0" index="0" speed="16.00" length="14.96" width="3.30" shape="410.64,1936.74 414.05,1935.19 417.39,1933.51 420.65,1931.69 423.82,1929.70"/>
    </edge>
    <edge id=":750_0" function="internal">
        <lane id=":750_0_0" index="0" speed="6.39" length="12.84" width="3.30" shape="317.54,1980.35 313.74,1981.45 311.34,1980.87 310.35,1978.61 310.77,1974.68"/>
    </edge>
    <edge id=":750_1" function="internal">
        <lane id=":750_1_0" index="0" speed="4.08" length="4.28" width="3.30" shape="313.98,1975.43 313.84,1976.74 314.17,1977.49 314.97,1977.69 316.24,1977.32"/>
    </edge>
    <edge id=":752_0" function="internal">
        <lane id=":752_0_0" index="0" speed="6.20" length="10.01" width="3.30" shape="4.71,1676.42 1.82,1676.32 -0.03,1675.30 -0.86,1673.34 -0.66,1670.47"/>
    </edge>
    <edge id=":752_1" function="internal">
        <lane id=":752_1_0" index="0" speed="3.98" length="3.34" width="3.30" shape="2.57,1671.16 2.50,1672.12 2.78,1672.77 3.40,1673.11 4.36,1673.14"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="11.09" length="20.21" width="3.30" shape="1197.13,1227.30 1200.74,1230.79 1202.89,1234.96 1203.56,1239.81 1202.76,1245.34"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" speed="7.68" length="7.68" width="3.30" shape="1197.13,1227.30 1200.75,1230.85 1201.35,1233.38"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" speed="7.68" length="10.35" width="3.30" shape="1201.35,1233.38 1201.55,1234.22 1199.52,1237.41 1194.66,1240.41"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" speed="5.98" length="10.32" width="3.30" shape="1193.28,1237.41 1196.18,1235.66 1197.47,1233.83 1197.14,1231.93 1195.19,1229.97"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" speed="7.47" length="18.62" width="3.30" shape="1193.28,1237.41 1198.80,1235.62 1202.23,1236.34 1203.55,1239.59 1202.76,1245.34"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" speed="5.57" length="9.63" width="3.30" shape="1199.57,1244.51 1199.98,1241.53 1199.29,1239.85 1197.52,1239.48 1194.66,1240.41"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" speed="9.98" length="16.22" width="3.30" shape="1199.57,1244.51 1200.23,1240.02 1199.73,1236.10 1198.04,1232.75 1195.19,1229.97"/>
    </edge>
    <edge id=":837_0" function="internal">
        <lane id=":837_0_0" index="0" speed="6.52" length="4.59" width="3.30" shape="627.39,1153.70 627.45,1152.52 627.77,1151.45 628.34,1150.49 629.17,1149.65"/>
    </edge>
    <edge id=":837_1" function="internal">
        <lane id=":837_1_0" index="0" speed="4.15" length="1.53" width="3.30" shape="631.28,1152.18 631.00,1152.47 630.81,1152.78 630.71,1153.14 630.69,1153.53"/>
    </edge>
    <edge id=":84_0" function="internal">
        <lane id=":84_0_0" index="0" speed="16.00" length="17.95" width="3.30" shape="1212.26,1707.49 1208.34,1708.93 1203.66,1709.77 1198.88,1710.08 1194.66,1709.90"/>
    </edge>
    <edge id=":84_1" function="internal">
        <lane id=":84_1_0" index="0" speed="8.72" length="4.65" width="3.30" shape="1212.26,1707.49 1208.46,1708.64 1207.80,1708.51"/>
    </edge>
    <edge id=":84_6" function="internal">
        <lane id=":84_6_0" index="0" speed="8.72" length="12.25" width="3.30" shape="1207.80,1708.51 1204.94,1707.96 1201.70,1705.46 1198.75,1701.12"/>
    </edge>
    <edge id=":84_2" function="internal">
        <lane id=":84_2_0" index="0" speed="7.34" length="11.64" width="3.30" shape="1201.66,1699.56 1203.76,1702.73 1205.97,1704.62 1208.29,1705.24 1210.73,1704.57"/>
    </edge>
    <edge id=":84_3" function="internal">
        <lane id=":84_3_0" index="0" speed="7.46" length="17.79" width="3.30" shape="1201.66,1699.56 1203.60,1704.64 1203.08,1708.06 1200.10,1709.81 1194.66,1709.90"/>
    </edge>
    <edge id=":84_4" function="internal">
        <lane id=":84_4_0" index="0" speed="5.64" length="9.47" width="3.30" shape="1195.03,1706.62 1197.92,1706.57 1199.51,1705.64 1199.78,1703.82 1198.75,1701.12"/>
    </edge>
    <edge id=":84_5" function="internal">
        <lane id=":84_5_0" index="0" speed="16.00" length="16.04" width="3.30" shape="1195.03,1706.62 1198.95,1706.86 1203.08,1706.67 1207.11,1705.95 1210.73,1704.57"/>
    </edge>
    <edge id=":88_0" function="internal">
        <lane id=":88_0_0" index="0" speed="16.00" length="0.54" width="3.30" shape="1502.37,1323.85 1502.21,1323.82 1502.10,1323.81 1501.99,1323.81 1501.83,1323.83"/>
    </edge>
    <edge id=":88_1" function="internal">
        <lane id=":88_1_0" index="0" speed="12.11" length="1.61" width="3.30" shape="1501.43,1320.55 1501.90,1320.50 1502.23,1320.49 1502.56,1320.53 1503.03,1320.62"/>
    </edge>

    <edge id="-10" from="4" to="2" priority="-1">
        <lane id="-10_0" index="0" speed="16.00" length="137.14" width="3.30" shape="895.09,1225.41 824.98,1343.27"/>
    </edge>
    <edge id="-1005" from="750" to="744" priority="-1">
        <lane id="-1005_0" index="0" speed="16.00" length="102.76" width="3.30" shape="316.24,1977.32 410.64,1936.74"/>
    </edge>
    <edge id="-1007" from="1006" to="744" priority="-1">
        <lane id="-1007_0" index="0" speed="16.00" length="185.76" width="3.30" shape="580.30,1829.53 425.65,1932.44"/>
    </edge>
    <edge id="-105" from="104" to="54" priority="-1">
        <lane id="-105_0" index="0" speed="16.00" length="180.79" width="3.30" shape="1451.49,1515.07 1393.59,1343.80"/>
    </edge>
    <edge id="-112" from="84" to="72" priority="-1">
        <lane id="-112_0" index="0" speed="16.00" length="168.80" width="3.30" shape="1194.66,1709.90 1026.91,1691.12"/>
    </edge>
    <edge id="-116" from="115" to="72" priority="-1">
        <lane id="-116_0" index="0" speed="16.00" length="126.07" width="3.30" shape="1014.82,1824.76 1016.20,1698.69"/>
    </edge>
    <edge id="-118" from="117" to="72" priority="-1">
        <lane id="-118_0" index="0" speed="16.00" length="231.85" width="3.30" shape="815.60,1821.35 1008.52,1692.77"/>
    </edge>
    <edge id="-12" from="11" to="2" priority="-1">
        <lane id="-12_0" index="0" speed="16.00" length="165.74" width="3.30" shape="648.35,1387.43 810.16,1351.59"/>
    </edge>
    <edge id="-120" from="119" to="72" priority="-1">
        <lane id="-120_0" index="0" speed="16.00" length="176.71" width="3.30" shape="862.66,1586.55 1011.26,1682.18"/>
    </edge>
    <edge id="-227" from="119" to="31" priority="-1">
        <lane id="-227_0" index="0" speed="16.00" length="105.20" width="3.30" shape="849.51,1574.42 826.57,1471.75"/>
    </edge>
    <edge id="-234" from="119" to="117" priority="-1">
        <lane id="-234_0" index="0" speed="16.00" length="231.77" width="3.30" shape="853.03,1591.39 813.06,1819.69"/>
    </edge>
    <edge id="-249" from="248" to="119" priority="-1">
        <lane id="-249_0" index="0" speed="16.00" length="110.62" width="3.30" shape="966.42,1539.92 863.32,1580.01"/>
    </edge>
    <edge id="-257" from="256" to="119" priority="-1">
        <lane id="-257_0" index="0" speed="16.00" length="225.54" width="3.30" shape="619.63,1565.09 844.67,1580.07"/>
    </edge>
    <edge id="-261" from="260" to="88" priority="-1">
        <lane id="-261_0" index="0" speed="16.00" length="187.89" width="3.30" shape="1686.46,1361.43 1502.37,1323.85"/>
    </edge>
    <edge id="-265" from="248" to="31" priority="-1">
        <lane id="-265_0" index="0" speed="16.00" length="146.60" width="3.30" shape="965.38,1533.84 834.84,1467.12"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="16.00" length="150.90" width="3.30" shape="828.50,1348.79 978.62,1333.49"/>
    </edge>
    <edge id="-32" from="31" to="2" priority="-1">
        <lane id="-32_0" index="0" speed="16.00" length="95.70" width="3.30" shape="823.72,1454.90 817.06,1359.43"/>
    </edge>
    <edge id="-34" from="33" to="4" priority="-1">
        <lane id="-34_0" index="0" speed="16.00" length="217.12" width="3.30" shape="939.17,992.45 901.74,1206.31"/>
    </edge>
    <edge id="-378" from="377" to="260" priority="-1">
        <lane id="-378_0" index="0" speed="16.00" length="186.73" width="3.30" shape="1878.77,1426.75 1702.36,1365.55"/>
    </edge>
    <edge id="-384" from="383" to="260" priority="-1">
        <lane id="-384_0" index="0" speed="16.00" length="109.85" width="3.30" shape="1709.48,1245.00 1699.04,1354.35"/>
    </edge>
    <edge id="-390" from="389" to="260" priority="-1">
        <lane id="-390_0" index="0" speed="16.00" length="123.33" width="3.30" shape="1601.86,1455.71 1688.42,1367.85"/>
    </edge>
    <edge id="-392" from="389" to="104" priority="-1">
        <lane id="-392_0" index="0" speed="16.00" length="152.36" width="3.30" shape="1602.67,1459.08 1463.11,1520.20"/>
    </edge>
    <edge id="-40" from="39" to="4" priority="-1">
        <lane id="-40_0" index="0" speed="16.00" length="181.51" width="3.30" shape="1078.63,1153.69 907.87,1215.23"/>
    </edge>
    <edge id="-402" from="11" to="256" priority="-1">
        <lane id="-402_0" index="0" speed="16.00" length="159.15" width="3.30" shape="640.86,1401.58 614.83,1558.59"/>
    </edge>
    <edge id="-407" from="406" to="377" priority="-1">
        <lane id="-407_0" index="0" speed="16.00" length="92.98" width="3.30" shape="1930.29,1519.70 1889.87,1435.97"/>
    </edge>
    <edge id="-413" from="412" to="377" priority="-1">
        <lane id="-413_0" index="0" speed="16.00" length="219.32" width="3.30" shape="2105.94,1363.55 1896.12,1427.42"/>
    </edge>
    <edge id="-415" from="414" to="377" priority="-1">
        <lane id="-415_0" index="0" speed="16.00" length="117.32" width="3.30" shape="1877.72,1302.14 1888.73,1418.93"/>
    </edge>
    <edge id="-428" from="427" to="70" priority="-1">
        <lane id="-428_0" index="0" speed="16.00" length="152.92" width="3.30" shape="1359.86,1619.91 1224.43,1548.91"/>
    </edge>
    <edge id="-433" from="427" to="84" priority="-1">
        <lane id="-433_0" index="0" speed="16.00" length="168.31" width="3.30" shape="1361.39,1629.47 1212.26,1707.49"/>
    </edge>
    <edge id="-438" from="437" to="414" priority="-1">
        <lane id="-438_0" index="0" speed="16.00" length="121.00" width="3.30" shape="1792.34,1195.24 1870.00,1288.02"/>
    </edge>
    <edge id="-443" from="427" to="104" priority="-1">
        <lane id="-443_0" index="0" speed="16.00" length="120.35" width="3.30" shape="1372.78,1617.09 1450.45,1525.16"/>
    </edge>
    <edge id="-448" from="447" to="11" priority="-1">
        <lane id="-448_0" index="0" speed="16.00" length="209.78" width="3.30" shape="445.81,1493.33 630.77,1394.35"/>
    </edge>
    <edge id="-452" from="451" to="61" priority="-1">
        <lane id="-452_0" index="0" speed="16.00" length="182.97" width="3.30" shape="867.22,704.49 854.47,887.02"/>
    </edge>
    <edge id="-459" from="447" to="256" priority="-1">
        <lane id="-459_0" index="0" speed="16.00" length="166.02" width="3.30" shape="447.78,1502.54 603.11,1561.15"/>
    </edge>
    <edge id="-465" from="464" to="437" priority="-1">
        <lane id="-465_0" index="0" speed="16.00" length="166.57" width="3.30" shape="1647.89,1076.00 1777.40,1180.74"/>
    </edge>
    <edge id="-469" from="468" to="437" priority="-1">
        <lane id="-469_0" index="0" speed="16.00" length="154.93" width="3.30" shape="1809.67,1026.05 1787.92,1179.44"/>
    </edge>
    <edge id="-48" from="47" to="4" priority="-1">
        <lane id="-48_0" index="0" speed="16.00" length="202.37" width="3.30" shape="762.41,1052.24 892.34,1207.39"/>
    </edge>
    <edge id="-481" from="480" to="437" priority="-1">
        <lane id="-481_0" index="0" speed="16.00" length="103.45" width="3.30" shape="1896.20,1169.02 1794.65,1188.73"/>
    </edge>
    <edge id="-49" from="8" to="6" priority="-1">
        <lane id="-49_0" index="0" speed="16.00" length="165.80" width="3.30" shape="1202.76,1245.34 1160.76,1405.74"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" speed="16.00" length="129.24" width="3.30" shape="904.92,1222.96 983.91,1325.25"/>
    </edge>
    <edge id="-53" from="52" to="6" priority="-1">
        <lane id="-53_0" index="0" speed="16.00" length="112.84" width="3.30" shape="1113.10,1526.79 1152.61,1421.09"/>
    </edge>
    <edge id="-549" from="548" to="437" priority="-1">
        <lane id="-549_0" index="0" speed="16.00" length="125.60" width="3.30" shape="1650.77,1214.72 1773.81,1189.52"/>
    </edge>
    <edge id="-55" from="54" to="6" priority="-1">
        <lane id="-55_0" index="0" speed="16.00" length="230.27" width="3.30" shape="1384.95,1339.96 1166.72,1413.44"/>
    </edge>
    <edge id="-556" from="555" to="447" priority="-1">
        <lane id="-556_0" index="0" speed="16.00" length="93.40" width="3.30" shape="341.07,1523.76 431.34,1499.80"/>
    </edge>
    <edge id="-56" from="39" to="8" priority="-1">
        <lane id="-56_0" index="0" speed="16.00" length="129.78" width="3.30" shape="1092.01,1151.18 1197.13,1227.30"/>
    </edge>
    <edge id="-560" from="559" to="451" priority="-1">
        <lane id="-560_0" index="0" speed="16.00" length="188.93" width="3.30" shape="1061.75,698.37 872.83,699.24"/>
    </edge>
    <edge id="-564" from="563" to="451" priority="-1">
        <lane id="-564_0" index="0" speed="16.00" length="234.08" width="3.30" shape="762.78,481.11 865.00,691.69"/>
    </edge>
    <edge id="-566" from="559" to="65" priority="-1">
        <lane id="-566_0" index="0" speed="16.00" length="161.02" width="3.30" shape="1070.56,702.27 1101.91,860.21"/>
    </edge>
    <edge id="-576" from="468" to="464" priority="-1">
        <lane id="-576_0" index="0" speed="16.00" length="160.16" width="3.30" shape="1801.02,1021.01 1648.09,1068.59"/>
    </edge>
    <edge id="-577" from="548" to="464" priority="-1">
        <lane id="-577_0" index="0" speed="16.00" length="132.05" width="3.30" shape="1645.50,1213.42 1636.98,1081.65"/>
    </edge>
    <edge id="-579" from="414" to="480" priority="-1">
        <lane id="-579_0" index="0" speed="16.00" length="115.06" width="3.30" shape="1876.30,1286.48 1901.19,1174.14"/>
    </edge>
    <edge id="-59" from="39" to="33" priority="-1">
        <lane id="-59_0" index="0" speed="16.00" length="203.26" width="3.30" shape="1079.32,1143.59 945.36,990.71"/>
    </edge>
    <edge id="-590" from="589" to="555" priority="-1">
        <lane id="-590_0" index="0" speed="16.00" length="188.12" width="3.30" shape="407.91,1708.77 335.45,1535.17"/>
    </edge>
    <edge id="-60" from="47" to="33" priority="-1">
        <lane id="-60_0" index="0" speed="16.00" length="176.70" width="3.30" shape="763.22,1042.12 929.78,983.10"/>
    </edge>
    <edge id="-600" from="599" to="555" priority="-1">
        <lane id="-600_0" index="0" speed="16.00" length="141.44" width="3.30" shape="184.36,1504.27 324.38,1524.31"/>
    </edge>
    <edge id="-604" from="603" to="555" priority="-1">
        <lane id="-604_0" index="0" speed="16.00" length="107.30" width="3.30" shape="288.42,1419.32 331.50,1517.59"/>
    </edge>
    <edge id="-612" from="611" to="559" priority="-1">
        <lane id="-612_0" index="0" speed="16.00" length="212.80" width="3.30" shape="1197.40,521.71 1072.03,693.65"/>
    </edge>
    <edge id="-614" from="613" to="563" priority="-1">
        <lane id="-614_0" index="0" speed="16.00" length="121.07" width="3.30" shape="673.96,375.59 753.53,466.84"/>
    </edge>
    <edge id="-618" from="617" to="563" priority="-1">
        <lane id="-618_0" index="0" speed="16.00" length="221.71" width="3.30" shape="909.68,302.09 763.76,469.01"/>
    </edge>
    <edge id="-62" from="61" to="33" priority="-1">
        <lane id="-62_0" index="0" speed="16.00" length="116.75" width="3.30" shape="854.91,888.26 934.48,973.70"/>
    </edge>
    <edge id="-620" from="619" to="563" priority="-1">
        <lane id="-620_0" index="0" speed="16.00" length="111.72" width="3.30" shape="676.06,562.92 750.23,479.37"/>
    </edge>
    <edge id="-627" from="589" to="256" priority="-1">
        <lane id="-627_0" index="0" speed="16.00" length="230.88" width="3.30" shape="418.21,1709.47 602.90,1570.92"/>
    </edge>
    <edge id="-645" from="644" to="589" priority="-1">
        <lane id="-645_0" index="0" speed="16.00" length="122.61" width="3.30" shape="348.05,1826.54 408.41,1719.81"/>
    </edge>
    <edge id="-646" from="603" to="599" priority="-1">
        <lane id="-646_0" index="0" speed="16.00" length="127.09" width="3.30" shape="282.87,1420.01 182.77,1498.31"/>
    </edge>
    <edge id="-650" from="649" to="599" priority="-1">
        <lane id="-650_0" index="0" speed="16.00" length="121.64" width="3.30" shape="50.80,1457.35 164.85,1499.64"/>
    </edge>
    <edge id="-652" from="651" to="599" priority="-1">
        <lane id="-652_0" index="0" speed="16.00" length="133.46" width="3.30" shape="197.77,1646.69 172.96,1515.56"/>
    </edge>
    <edge id="-656" from="655" to="599" priority="-1">
        <lane id="-656_0" index="0" speed="16.00" length="211.83" width="3.30" shape="172.64,1281.69 174.08,1493.52"/>
    </edge>
    <edge id="-66" from="65" to="33" priority="-1">
        <lane id="-66_0" index="0" speed="16.00" length="190.64" width="3.30" shape="1099.99,865.16 946.52,978.25"/>
    </edge>
    <edge id="-688" from="687" to="599" priority="-1">
        <lane id="-688_0" index="0" speed="16.00" length="130.00" width="3.30" shape="83.35,1613.76 164.24,1511.99"/>
    </edge>
    <edge id="-693" from="692" to="611" priority="-1">
        <lane id="-693_0" index="0" speed="16.00" length="103.79" width="3.30" shape="1304.80,481.50 1206.33,514.28"/>
    </edge>
    <edge id="-699" from="698" to="611" priority="-1">
        <lane id="-699_0" index="0" speed="16.00" length="230.34" width="3.30" shape="990.86,401.75 1194.54,509.32"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" speed="16.00" length="167.45" width="3.30" shape="1148.68,1413.11 997.85,1340.37"/>
    </edge>
    <edge id="-701" from="698" to="617" priority="-1">
        <lane id="-701_0" index="0" speed="16.00" length="122.79" width="3.30" shape="987.57,403.13 917.20,302.50"/>
    </edge>
    <edge id="-705" from="704" to="617" priority="-1">
        <lane id="-705_0" index="0" speed="16.00" length="198.28" width="3.30" shape="797.73,125.30 911.09,287.97"/>
    </edge>
    <edge id="-71" from="70" to="52" priority="-1">
        <lane id="-71_0" index="0" speed="16.00" length="102.65" width="3.30" shape="1223.84,1548.73 1121.76,1537.83"/>
    </edge>
    <edge id="-715" from="714" to="617" priority="-1">
        <lane id="-715_0" index="0" speed="16.00" length="187.03" width="3.30" shape="1077.80,190.26 920.96,292.16"/>
    </edge>
    <edge id="-729" from="728" to="412" priority="-1">
        <lane id="-729_0" index="0" speed="16.00" length="136.12" width="3.30" shape="2139.52,1227.18 2109.32,1359.92"/>
    </edge>
    <edge id="-73" from="72" to="52" priority="-1">
        <lane id="-73_0" index="0" speed="16.00" length="160.82" width="3.30" shape="1021.35,1679.76 1105.25,1542.57"/>
    </edge>
    <edge id="-732" from="728" to="480" priority="-1">
        <lane id="-732_0" index="0" speed="16.00" length="226.30" width="3.30" shape="2132.06,1219.69 1911.52,1168.93"/>
    </edge>
    <edge id="-739" from="651" to="644" priority="-1">
        <lane id="-739_0" index="0" speed="16.00" length="211.80" width="3.30" shape="208.94,1661.41 340.86,1827.10"/>
    </edge>
    <edge id="-745" from="744" to="644" priority="-1">
        <lane id="-745_0" index="0" speed="16.00" length="104.86" width="3.30" shape="412.62,1929.44 350.40,1845.04"/>
    </edge>
    <edge id="-751" from="750" to="644" priority="-1">
        <lane id="-751_0" index="0" speed="16.00" length="132.59" width="3.30" shape="310.77,1974.68 340.96,1845.57"/>
    </edge>
    <edge id="-753" from="752" to="649" priority="-1">
        <lane id="-753_0" index="0" speed="16.00" length="214.26" width="3.30" shape="-0.66,1670.47 44.24,1460.96"/>
    </edge>
    <edge id="-755" from="752" to="651" priority="-1">
        <lane id="-755_0" index="0" speed="16.00" length="188.83" width="3.30" shape="4.36,1673.14 192.12,1653.10"/>
    </edge>
    <edge id="-833" from="832" to="651" priority="-1">
        <lane id="-833_0" index="0" speed="16.00" length="185.06" width="3.30" shape="158.54,1845.29 196.90,1664.25"/>
    </edge>
    <edge id="-838" from="837" to="11" priority="-1">
        <lane id="-838_0" index="0" speed="16.00" length="229.53" width="3.30" shape="630.69,1153.53 642.24,1382.77"/>
    </edge>
    <edge id="-841" from="840" to="692" priority="-1">
        <lane id="-841_0" index="0" speed="16.00" length="95.98" width="3.30" shape="1412.04,508.44 1320.07,481.02"/>
    </edge>
    <edge id="-843" from="842" to="692" priority="-1">
        <lane id="-843_0" index="0" speed="16.00" length="172.07" width="3.30" shape="1298.64,657.57 1310.49,485.91"/>
    </edge>
    <edge id="-847" from="846" to="704" priority="-1">
        <lane id="-847_0" index="0" speed="16.00" length="197.72" width="3.30" shape="959.05,1.34 799.04,117.50"/>
    </edge>
    <edge id="-849" from="848" to="704" priority="-1">
        <lane id="-849_0" index="0" speed="16.00" length="232.20" width="3.30" shape="572.79,28.42 787.57,116.65"/>
    </edge>
    <edge id="-85" from="84" to="52" priority="-1">
        <lane id="-85_0" index="0" speed="16.00" length="177.18" width="3.30" shape="1198.75,1701.12 1115.13,1544.91"/>
    </edge>
    <edge id="-853" from="852" to="714" priority="-1">
        <lane id="-853_0" index="0" speed="16.00" length="102.52" width="3.30" shape="1151.04,264.31 1079.88,190.50"/>
    </edge>
    <edge id="-858" from="837" to="47" priority="-1">
        <lane id="-858_0" index="0" speed="16.00" length="155.75" width="3.30" shape="629.17,1149.65 748.86,1049.99"/>
    </edge>
    <edge id="-87" from="86" to="54" priority="-1">
        <lane id="-87_0" index="0" speed="16.00" length="163.89" width="3.30" shape="1289.22,1197.54 1388.66,1327.81"/>
    </edge>
    <edge id="-89" from="88" to="54" priority="-1">
        <lane id="-89_0" index="0" speed="16.00" length="101.83" width="3.30" shape="1501.83,1323.83 1400.77,1336.30"/>
    </edge>
    <edge id="-9" from="8" to="1" priority="-1">
        <lane id="-9_0" index="0" speed="16.00" length="215.32" width="3.30" shape="1194.66,1240.41 999.33,1331.00"/>
    </edge>
    <edge id="-966" from="965" to="406" priority="-1">
        <lane id="-966_0" index="0" speed="16.00" length="217.55" width="3.30" shape="2150.11,1486.30 1935.57,1522.43"/>
    </edge>
    <edge id="-969" from="968" to="728" priority="-1">
        <lane id="-969_0" index="0" speed="16.00" length="165.06" width="3.30" shape="2243.92,1084.03 2144.53,1215.82"/>
    </edge>
    <edge id="-972" from="971" to="468" priority="-1">
        <lane id="-972_0" index="0" speed="16.00" length="151.61" width="3.30" shape="1936.41,918.19 1817.55,1012.29"/>
    </edge>
    <edge id="-998" from="997" to="468" priority="-1">
        <lane id="-998_0" index="0" speed="16.00" length="112.57" width="3.30" shape="1917.38,1072.82 1816.79,1022.29"/>
    </edge>
    <edge id="10" from="2" to="4" priority="-1">
        <lane id="10_0" index="0" speed="16.00" length="137.14" width="3.30" shape="822.15,1341.59 892.26,1223.73"/>
    </edge>
    <edge id="1005" from="744" to="750" priority="-1">
        <lane id="1005_0" index="0" speed="16.00" length="102.76" width="3.30" shape="411.95,1939.77 317.54,1980.35"/>
    </edge>
    <edge id="1007" from="744" to="1006" priority="-1">
        <lane id="1007_0" index="0" speed="16.00" length="185.76" width="3.30" shape="423.82,1929.70 578.47,1826.78"/>
    </edge>
    <edge id="105" from="54" to="104" priority="-1">
        <lane id="105_0" index="0" speed="16.00" length="180.79" width="3.30" shape="1396.72,1342.74 1454.62,1514.01"/>
    </edge>
    <edge id="112" from="72" to="84" priority="-1">
        <lane id="112_0" index="0" speed="16.00" length="168.80" width="3.30" shape="1027.28,1687.84 1195.03,1706.62"/>
    </edge>
    <edge id="116" from="72" to="115" priority="-1">
        <lane id="116_0" index="0" speed="16.00" length="126.07" width="3.30" shape="1019.50,1698.73 1018.12,1824.79"/>
    </edge>
    <edge id="118" from="72" to="117" priority="-1">
        <lane id="118_0" index="0" speed="16.00" length="231.85" width="3.30" shape="1010.35,1695.52 817.43,1824.09"/>
    </edge>
    <edge id="12" from="2" to="11" priority="-1">
        <lane id="12_0" index="0" speed="16.00" length="165.74" width="3.30" shape="810.88,1354.81 649.06,1390.65"/>
    </edge>
    <edge id="120" from="72" to="119" priority="-1">
        <lane id="120_0" index="0" speed="16.00" length="176.71" width="3.30" shape="1009.47,1684.96 860.87,1589.33"/>
    </edge>
    <edge id="227" from="31" to="119" priority="-1">
        <lane id="227_0" index="0" speed="16.00" length="105.20" width="3.30" shape="829.79,1471.03 852.73,1573.70"/>
    </edge>
    <edge id="234" from="117" to="119" priority="-1">
        <lane id="234_0" index="0" speed="16.00" length="231.77" width="3.30" shape="809.81,1819.12 849.78,1590.82"/>
    </edge>
    <edge id="249" from="119" to="248" priority="-1">
        <lane id="249_0" index="0" speed="16.00" length="110.62" width="3.30" shape="862.12,1576.94 965.22,1536.84"/>
    </edge>
    <edge id="257" from="119" to="256" priority="-1">
        <lane id="257_0" index="0" speed="16.00" length="225.54" width="3.30" shape="844.45,1583.36 619.41,1568.38"/>
    </edge>
    <edge id="261" from="88" to="260" priority="-1">
        <lane id="261_0" index="0" speed="16.00" length="187.89" width="3.30" shape="1503.03,1320.62 1687.12,1358.19"/>
    </edge>
    <edge id="265" from="31" to="248" priority="-1">
        <lane id="265_0" index="0" speed="16.00" length="146.60" width="3.30" shape="836.34,1464.18 966.88,1530.90"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="16.00" length="150.90" width="3.30" shape="978.96,1336.77 828.84,1352.07"/>
    </edge>
    <edge id="32" from="2" to="31" priority="-1">
        <lane id="32_0" index="0" speed="16.00" length="95.70" width="3.30" shape="820.36,1359.20 827.01,1454.67"/>
    </edge>
    <edge id="34" from="4" to="33" priority="-1">
        <lane id="34_0" index="0" speed="16.00" length="217.12" width="3.30" shape="898.49,1205.74 935.92,991.88"/>
    </edge>
    <edge id="378" from="260" to="377" priority="-1">
        <lane id="378_0" index="0" speed="16.00" length="186.73" width="3.30" shape="1703.44,1362.43 1879.85,1423.63"/>
    </edge>
    <edge id="384" from="260" to="383" priority="-1">
        <lane id="384_0" index="0" speed="16.00" length="109.85" width="3.30" shape="1695.76,1354.03 1706.19,1244.69"/>
    </edge>
    <edge id="390" from="260" to="389" priority="-1">
        <lane id="390_0" index="0" speed="16.00" length="123.33" width="3.30" shape="1690.77,1370.17 1604.21,1458.02"/>
    </edge>
    <edge id="392" from="104" to="389" priority="-1">
        <lane id="392_0" index="0" speed="16.00" length="152.36" width="3.30" shape="1461.79,1517.18 1601.35,1456.06"/>
    </edge>
    <edge id="40" from="4" to="39" priority="-1">
        <lane id="40_0" index="0" speed="16.00" length="181.51" width="3.30" shape="906.76,1212.12 1077.51,1150.59"/>
    </edge>
    <edge id="402" from="256" to="11" priority="-1">
        <lane id="402_0" index="0" speed="16.00" length="159.15" width="3.30" shape="611.58,1558.05 637.61,1401.04"/>
    </edge>
    <edge id="407" from="377" to="406" priority="-1">
        <lane id="407_0" index="0" speed="16.00" length="92.98" width="3.30" shape="1892.84,1434.54 1933.27,1518.27"/>
    </edge>
    <edge id="413" from="377" to="412" priority="-1">
        <lane id="413_0" index="0" speed="16.00" length="219.32" width="3.30" shape="1895.15,1424.26 2104.97,1360.40"/>
    </edge>
    <edge id="415" from="377" to="414" priority="-1">
        <lane id="415_0" index="0" speed="16.00" length="117.32" width="3.30" shape="1885.44,1419.24 1874.43,1302.45"/>
    </edge>
    <edge id="428" from="70" to="427" priority="-1">
        <lane id="428_0" index="0" speed="16.00" length="152.92" width="3.30" shape="1225.96,1545.99 1361.39,1616.98"/>
    </edge>
    <edge id="433" from="84" to="427" priority="-1">
        <lane id="433_0" index="0" speed="16.00" length="168.31" width="3.30" shape="1210.73,1704.57 1359.86,1626.54"/>
    </edge>
    <edge id="438" from="414" to="437" priority="-1">
        <lane id="438_0" index="0" speed="16.00" length="121.00" width="3.30" shape="1867.47,1290.14 1789.81,1197.35"/>
    </edge>
    <edge id="443" from="104" to="427" priority="-1">
        <lane id="443_0" index="0" speed="16.00" length="120.35" width="3.30" shape="1452.97,1527.28 1375.30,1619.22"/>
    </edge>
    <edge id="448" from="11" to="447" priority="-1">
        <lane id="448_0" index="0" speed="16.00" length="209.78" width="3.30" shape="632.33,1397.26 447.37,1496.24"/>
    </edge>
    <edge id="452" from="61" to="451" priority="-1">
        <lane id="452_0" index="0" speed="16.00" length="182.97" width="3.30" shape="851.18,886.79 863.93,704.26"/>
    </edge>
    <edge id="459" from="256" to="447" priority="-1">
        <lane id="459_0" index="0" speed="16.00" length="166.02" width="3.30" shape="601.95,1564.24 446.62,1505.62"/>
    </edge>
    <edge id="465" from="437" to="464" priority="-1">
        <lane id="465_0" index="0" speed="16.00" length="166.57" width="3.30" shape="1775.33,1183.31 1645.81,1078.57"/>
    </edge>
    <edge id="469" from="437" to="468" priority="-1">
        <lane id="469_0" index="0" speed="16.00" length="154.93" width="3.30" shape="1784.66,1178.98 1806.40,1025.59"/>
    </edge>
    <edge id="48" from="4" to="47" priority="-1">
        <lane id="48_0" index="0" speed="16.00" length="202.37" width="3.30" shape="889.81,1209.51 759.88,1054.36"/>
    </edge>
    <edge id="481" from="437" to="480" priority="-1">
        <lane id="481_0" index="0" speed="16.00" length="103.45" width="3.30" shape="1794.02,1185.49 1895.57,1165.78"/>
    </edge>
    <edge id="49" from="6" to="8" priority="-1">
        <lane id="49_0" index="0" speed="16.00" length="165.80" width="3.30" shape="1157.57,1404.90 1199.57,1244.51"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" speed="16.00" length="129.24" width="3.30" shape="981.30,1327.26 902.31,1224.98"/>
    </edge>
    <edge id="53" from="6" to="52" priority="-1">
        <lane id="53_0" index="0" speed="16.00" length="112.84" width="3.30" shape="1155.70,1422.25 1116.19,1527.95"/>
    </edge>
    <edge id="549" from="437" to="548" priority="-1">
        <lane id="549_0" index="0" speed="16.00" length="125.60" width="3.30" shape="1774.47,1192.76 1651.43,1217.95"/>
    </edge>
    <edge id="55" from="6" to="54" priority="-1">
        <lane id="55_0" index="0" speed="16.00" length="230.27" width="3.30" shape="1165.66,1410.31 1383.89,1336.83"/>
    </edge>
    <edge id="556" from="447" to="555" priority="-1">
        <lane id="556_0" index="0" speed="16.00" length="93.40" width="3.30" shape="432.19,1502.99 341.92,1526.95"/>
    </edge>
    <edge id="56" from="8" to="39" priority="-1">
        <lane id="56_0" index="0" speed="16.00" length="129.78" width="3.30" shape="1195.19,1229.97 1090.07,1153.85"/>
    </edge>
    <edge id="560" from="451" to="559" priority="-1">
        <lane id="560_0" index="0" speed="16.00" length="188.93" width="3.30" shape="872.81,695.94 1061.74,695.07"/>
    </edge>
    <edge id="564" from="451" to="563" priority="-1">
        <lane id="564_0" index="0" speed="16.00" length="234.08" width="3.30" shape="862.03,693.13 759.81,482.55"/>
    </edge>
    <edge id="566" from="65" to="559" priority="-1">
        <lane id="566_0" index="0" speed="16.00" length="161.02" width="3.30" shape="1098.68,860.86 1067.32,702.92"/>
    </edge>
    <edge id="576" from="464" to="468" priority="-1">
        <lane id="576_0" index="0" speed="16.00" length="160.16" width="3.30" shape="1647.11,1065.44 1800.04,1017.86"/>
    </edge>
    <edge id="577" from="464" to="548" priority="-1">
        <lane id="577_0" index="0" speed="16.00" length="132.05" width="3.30" shape="1640.28,1081.43 1648.79,1213.21"/>
    </edge>
    <edge id="579" from="480" to="414" priority="-1">
        <lane id="579_0" index="0" speed="16.00" length="115.06" width="3.30" shape="1904.41,1174.85 1879.53,1287.19"/>
    </edge>
    <edge id="59" from="33" to="39" priority="-1">
        <lane id="59_0" index="0" speed="16.00" length="203.26" width="3.30" shape="947.85,988.54 1081.80,1141.41"/>
    </edge>
    <edge id="590" from="555" to="589" priority="-1">
        <lane id="590_0" index="0" speed="16.00" length="188.12" width="3.30" shape="338.49,1533.90 410.96,1707.50"/>
    </edge>
    <edge id="60" from="33" to="47" priority="-1">
        <lane id="60_0" index="0" speed="16.00" length="176.70" width="3.30" shape="930.88,986.21 764.32,1045.23"/>
    </edge>
    <edge id="600" from="555" to="599" priority="-1">
        <lane id="600_0" index="0" speed="16.00" length="141.44" width="3.30" shape="323.91,1527.58 183.89,1507.54"/>
    </edge>
    <edge id="604" from="555" to="603" priority="-1">
        <lane id="604_0" index="0" speed="16.00" length="107.30" width="3.30" shape="328.47,1518.92 285.40,1420.65"/>
    </edge>
    <edge id="612" from="559" to="611" priority="-1">
        <lane id="612_0" index="0" speed="16.00" length="212.80" width="3.30" shape="1069.36,691.70 1194.74,519.77"/>
    </edge>
    <edge id="614" from="563" to="613" priority="-1">
        <lane id="614_0" index="0" speed="16.00" length="121.07" width="3.30" shape="751.04,469.00 671.47,377.76"/>
    </edge>
    <edge id="618" from="563" to="617" priority="-1">
        <lane id="618_0" index="0" speed="16.00" length="221.71" width="3.30" shape="761.27,466.84 907.20,299.92"/>
    </edge>
    <edge id="62" from="33" to="61" priority="-1">
        <lane id="62_0" index="0" speed="16.00" length="116.75" width="3.30" shape="932.06,975.95 852.49,890.51"/>
    </edge>
    <edge id="620" from="563" to="619" priority="-1">
        <lane id="620_0" index="0" speed="16.00" length="111.72" width="3.30" shape="752.69,481.56 678.53,565.11"/>
    </edge>
    <edge id="627" from="256" to="589" priority="-1">
        <lane id="627_0" index="0" speed="16.00" length="230.88" width="3.30" shape="604.88,1573.56 420.19,1712.11"/>
    </edge>
    <edge id="645" from="589" to="644" priority="-1">
        <lane id="645_0" index="0" speed="16.00" length="122.61" width="3.30" shape="411.28,1721.44 350.92,1828.16"/>
    </edge>
    <edge id="646" from="599" to="603" priority="-1">
        <lane id="646_0" index="0" speed="16.00" length="127.09" width="3.30" shape="180.73,1495.71 280.84,1417.41"/>
    </edge>
    <edge id="650" from="599" to="649" priority="-1">
        <lane id="650_0" index="0" speed="16.00" length="121.64" width="3.30" shape="163.70,1502.74 49.65,1460.45"/>
    </edge>
    <edge id="652" from="599" to="651" priority="-1">
        <lane id="652_0" index="0" speed="16.00" length="133.46" width="3.30" shape="176.21,1514.95 201.01,1646.08"/>
    </edge>
    <edge id="656" from="599" to="655" priority="-1">
        <lane id="656_0" index="0" speed="16.00" length="211.83" width="3.30" shape="170.78,1493.54 169.34,1281.72"/>
    </edge>
    <edge id="66" from="33" to="65" priority="-1">
        <lane id="66_0" index="0" speed="16.00" length="190.64" width="3.30" shape="944.56,975.60 1098.04,862.50"/>
    </edge>
    <edge id="688" from="599" to="687" priority="-1">
        <lane id="688_0" index="0" speed="16.00" length="130.00" width="3.30" shape="166.82,1514.04 85.93,1615.81"/>
    </edge>
    <edge id="693" from="611" to="692" priority="-1">
        <lane id="693_0" index="0" speed="16.00" length="103.79" width="3.30" shape="1205.29,511.15 1303.76,478.37"/>
    </edge>
    <edge id="699" from="611" to="698" priority="-1">
        <lane id="699_0" index="0" speed="16.00" length="230.34" width="3.30" shape="1193.00,512.23 989.31,404.67"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" speed="16.00" length="167.45" width="3.30" shape="999.28,1337.40 1150.11,1410.14"/>
    </edge>
    <edge id="701" from="617" to="698" priority="-1">
        <lane id="701_0" index="0" speed="16.00" length="122.79" width="3.30" shape="919.91,300.61 990.27,401.24"/>
    </edge>
    <edge id="705" from="617" to="704" priority="-1">
        <lane id="705_0" index="0" speed="16.00" length="198.28" width="3.30" shape="908.38,289.86 795.02,127.19"/>
    </edge>
    <edge id="71" from="52" to="70" priority="-1">
        <lane id="71_0" index="0" speed="16.00" length="102.65" width="3.30" shape="1122.11,1534.55 1224.19,1545.45"/>
    </edge>
    <edge id="715" from="617" to="714" priority="-1">
        <lane id="715_0" index="0" speed="16.00" length="187.03" width="3.30" shape="919.17,289.40 1076.00,187.50"/>
    </edge>
    <edge id="729" from="412" to="728" priority="-1">
        <lane id="729_0" index="0" speed="16.00" length="136.12" width="3.30" shape="2106.10,1359.18 2136.30,1226.45"/>
    </edge>
    <edge id="73" from="52" to="72" priority="-1">
        <lane id="73_0" index="0" speed="16.00" length="160.82" width="3.30" shape="1108.07,1544.29 1024.17,1681.49"/>
    </edge>
    <edge id="732" from="480" to="728" priority="-1">
        <lane id="732_0" index="0" speed="16.00" length="226.30" width="3.30" shape="1912.26,1165.71 2132.80,1216.48"/>
    </edge>
    <edge id="739" from="644" to="651" priority="-1">
        <lane id="739_0" index="0" speed="16.00" length="211.80" width="3.30" shape="338.28,1829.16 206.36,1663.46"/>
    </edge>
    <edge id="745" from="644" to="744" priority="-1">
        <lane id="745_0" index="0" speed="16.00" length="104.86" width="3.30" shape="353.05,1843.08 415.28,1927.48"/>
    </edge>
    <edge id="751" from="644" to="750" priority="-1">
        <lane id="751_0" index="0" speed="16.00" length="132.59" width="3.30" shape="344.18,1846.32 313.98,1975.43"/>
    </edge>
    <edge id="753" from="649" to="752" priority="-1">
        <lane id="753_0" index="0" speed="16.00" length="214.26" width="3.30" shape="47.46,1461.65 2.57,1671.16"/>
    </edge>
    <edge id="755" from="651" to="752" priority="-1">
        <lane id="755_0" index="0" speed="16.00" length="188.83" width="3.30" shape="192.47,1656.38 4.71,1676.42"/>
    </edge>
    <edge id="833" from="651" to="832" priority="-1">
        <lane id="833_0" index="0" speed="16.00" length="185.06" width="3.30" shape="200.13,1664.93 161.77,1845.98"/>
    </edge>
    <edge id="838" from="11" to="837" priority="-1">
        <lane id="838_0" index="0" speed="16.00" length="229.53" width="3.30" shape="638.94,1382.94 627.39,1153.70"/>
    </edge>
    <edge id="841" from="692" to="840" priority="-1">
        <lane id="841_0" index="0" speed="16.00" length="95.98" width="3.30" shape="1321.01,477.86 1412.98,505.28"/>
    </edge>
    <edge id="843" from="692" to="842" priority="-1">
        <lane id="843_0" index="0" speed="16.00" length="172.07" width="3.30" shape="1313.78,486.13 1301.93,657.80"/>
    </edge>
    <edge id="847" from="704" to="846" priority="-1">
        <lane id="847_0" index="0" speed="16.00" length="197.72" width="3.30" shape="797.10,114.83 957.11,-1.34"/>
    </edge>
    <edge id="849" from="704" to="848" priority="-1">
        <lane id="849_0" index="0" speed="16.00" length="232.20" width="3.30" shape="786.32,119.71 571.54,31.47"/>
    </edge>
    <edge id="85" from="52" to="84" priority="-1">
        <lane id="85_0" index="0" speed="16.00" length="177.18" width="3.30" shape="1118.04,1543.35 1201.66,1699.56"/>
    </edge>
    <edge id="853" from="714" to="852" priority="-1">
        <lane id="853_0" index="0" speed="16.00" length="102.52" width="3.30" shape="1082.26,188.21 1153.42,262.02"/>
    </edge>
    <edge id="858" from="47" to="837" priority="-1">
        <lane id="858_0" index="0" speed="16.00" length="155.75" width="3.30" shape="750.98,1052.53 631.28,1152.18"/>
    </edge>
    <edge id="87" from="54" to="86" priority="-1">
        <lane id="87_0" index="0" speed="16.00" length="163.89" width="3.30" shape="1386.04,1329.81 1286.60,1199.54"/>
    </edge>
    <edge id="89" from="54" to="88" priority="-1">
        <lane id="89_0" index="0" speed="16.00" length="101.83" width="3.30" shape="1400.36,1333.02 1501.43,1320.55"/>
    </edge>
    <edge id="9" from="1" to="8" priority="-1">
        <lane id="9_0" index="0" speed="16.00" length="215.32" width="3.30" shape="997.94,1328.00 1193.28,1237.41"/>
    </edge>
    <edge id="966" from="406" to="965" priority="-1">
        <lane id="966_0" index="0" speed="16.00" length="217.55" width="3.30" shape="1935.03,1519.18 2149.56,1483.05"/>
    </edge>
    <edge id="969" from="728" to="968" priority="-1">
        <lane id="969_0" index="0" speed="16.00" length="165.06" width="3.30" shape="2141.90,1213.83 2241.28,1082.04"/>
    </edge>
    <edge id="972" from="468" to="971" priority="-1">
        <lane id="972_0" index="0" speed="16.00" length="151.61" width="3.30" shape="1815.50,1009.70 1934.36,915.60"/>
    </edge>
    <edge id="998" from="468" to="997" priority="-1">
        <lane id="998_0" index="0" speed="16.00" length="112.57" width="3.30" shape="1818.27,1019.34 1918.86,1069.87"/>
    </edge>

    <junction id="1" type="priority" x="988.68" y="1334.12" incLanes="-7_0 -9_0 -5_0 -3_0" intLanes=":1_0_0 :1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_12_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_13_0" shape="997.13,1341.86 1000.00,1335.92 998.40,1334.76 998.20,1334.19 998.41,1333.62 999.01,1333.06 1000.02,1332.50 997.24,1326.51 994.81,1327.42 992.54,1327.82 990.45,1327.70 988.53,1327.06 986.79,1325.91 985.21,1324.24 979.99,1328.27 980.91,1330.08 980.83,1330.75 980.40,1331.27 979.60,1331.63 978.46,1331.84 979.13,1338.41 983.05,1338.07 986.01,1338.01 988.45,1338.29 990.82,1338.99 993.56,1340.16">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="1006" type="dead_end" x="579.39" y="1828.15" incLanes="1007_0" intLanes="" shape="579.39,1828.15 577.56,1825.41 579.39,1828.15"/>
    <junction id="104" type="priority" x="1455.49" y="1521.74" incLanes="-392_0 105_0 -443_0" intLanes=":104_0_0 :104_6_0 :104_2_0 :104_3_0 :104_4_0 :104_5_0" shape="1463.78,1521.72 1461.13,1515.67 1458.95,1516.14 1458.06,1515.93 1457.30,1515.41 1456.68,1514.60 1456.18,1513.49 1449.93,1515.60 1450.66,1518.96 1450.66,1520.44 1450.42,1521.79 1449.92,1523.01 1449.19,1524.09 1454.23,1528.35 1455.87,1526.48 1457.19,1525.17 1458.41,1524.24 1459.77,1523.49 1461.48,1522.71">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="11" type="priority" x="640.99" y="1390.75" incLanes="12_0 -838_0 -448_0 402_0" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_12_0 :11_6_0 :11_7_0 :11_8_0 :11_9_0 :11_10_0 :11_13_0" shape="649.42,1392.27 647.99,1385.82 645.80,1385.86 645.01,1385.47 644.43,1384.81 644.05,1383.89 643.88,1382.69 637.29,1383.02 636.61,1386.70 635.61,1388.39 634.18,1389.99 632.31,1391.49 629.99,1392.89 633.11,1398.71 635.00,1398.10 635.59,1398.28 635.95,1398.79 636.08,1399.62 635.98,1400.77 642.49,1401.85 643.07,1399.26 643.88,1397.07 644.92,1395.28 646.19,1393.88 647.69,1392.87">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="115" type="dead_end" x="1016.47" y="1824.77" incLanes="116_0" intLanes="" shape="1016.47,1824.77 1019.77,1824.81 1016.47,1824.77"/>
    <junction id="117" type="priority" x="810.10" y="1826.99" incLanes="118_0 -234_0" intLanes=":117_0_0 :117_1_0" shape="818.34,1825.47 814.68,1819.97 808.18,1818.84 807.72,1823.24 808.13,1826.32 809.39,1828.08 811.52,1828.53 814.50,1827.66">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="119" type="priority" x="852.95" y="1582.27" incLanes="120_0 -249_0 227_0 -257_0 234_0" intLanes=":119_0_0 :119_1_0 :119_2_0 :119_3_0 :119_4_0 :119_5_0 :119_6_0 :119_7_0 :119_8_0 :119_9_0 :119_10_0 :119_20_0 :119_12_0 :119_13_0 :119_14_0 :119_15_0 :119_16_0 :119_17_0 :119_21_0 :119_22_0" shape="859.98,1590.72 863.55,1585.17 862.09,1583.80 861.96,1583.18 862.22,1582.60 862.87,1582.05 863.91,1581.55 861.52,1575.40 859.60,1576.01 857.98,1576.24 856.63,1576.09 855.58,1575.55 854.82,1574.64 854.34,1573.34 847.90,1574.78 847.94,1576.92 847.56,1577.64 846.90,1578.13 845.98,1578.39 844.78,1578.42 844.34,1585.01 846.87,1585.76 847.66,1586.55 848.14,1587.60 848.31,1588.93 848.16,1590.54 854.66,1591.68 855.56,1589.82 856.33,1589.47 857.33,1589.50 858.54,1589.91">
        <request index="0"  response="00000000010000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000110000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11100111110001000000" foes="11101111110011100000" cont="0"/>
        <request index="3"  response="11000110001101000000" foes="11000110001111100000" cont="0"/>
        <request index="4"  response="10000100001000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="10000100011000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01110000111000000010" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011111000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000000000000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="11001110000011100111" cont="0"/>
        <request index="11" response="01110000000000000000" foes="01111110000011000110" cont="1"/>
        <request index="12" response="00100000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01100000111100000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="11100000111001000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="11100000110001100111" foes="11100000110001100111" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00000000011100000000" foes="00001110111111001110" cont="1"/>
        <request index="19" response="00000000011000000000" foes="00001100011000111110" cont="1"/>
    </junction>
    <junction id="2" type="priority" x="818.17" y="1351.50" incLanes="-32_0 3_0 -10_0 -12_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_12_0 :2_6_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0 :2_13_0" shape="815.42,1359.54 822.00,1359.08 822.64,1356.43 823.59,1355.43 824.97,1354.64 826.77,1354.07 829.00,1353.71 828.33,1347.15 826.35,1346.99 825.86,1346.59 825.71,1345.98 825.88,1345.16 826.40,1344.12 820.73,1340.74 819.13,1343.18 817.44,1345.26 815.66,1346.97 813.80,1348.33 811.85,1349.33 809.81,1349.97 811.23,1356.42 813.44,1356.38 814.23,1356.77 814.83,1357.42 815.22,1358.35">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="248" type="priority" x="972.68" y="1535.72" incLanes="265_0 249_0" intLanes=":248_0_0 :248_1_0" shape="967.63,1529.43 964.62,1535.31 967.02,1541.46 970.84,1539.64 973.18,1537.75 974.03,1535.78 973.38,1533.74 971.25,1531.62">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="256" type="priority" x="611.90" y="1566.23" incLanes="257_0 -402_0 -459_0 -627_0" intLanes=":256_0_0 :256_1_0 :256_12_0 :256_3_0 :256_4_0 :256_5_0 :256_6_0 :256_7_0 :256_13_0 :256_9_0 :256_10_0 :256_11_0" shape="619.30,1570.03 619.74,1563.44 617.60,1562.82 616.92,1562.16 616.51,1561.29 616.35,1560.18 616.46,1558.86 609.95,1557.78 608.97,1559.73 608.06,1560.21 606.88,1560.34 605.43,1560.14 603.70,1559.61 601.37,1565.78 603.09,1566.83 603.37,1567.44 603.27,1568.11 602.78,1568.82 601.91,1569.60 605.87,1574.88 608.35,1573.00 610.31,1571.61 612.05,1570.67 613.92,1570.12 616.23,1569.93">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110010110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="260" type="priority" x="1696.67" y="1361.83" incLanes="-378_0 -384_0 261_0 -390_0" intLanes=":260_0_0 :260_1_0 :260_12_0 :260_3_0 :260_4_0 :260_5_0 :260_6_0 :260_7_0 :260_13_0 :260_9_0 :260_10_0 :260_11_0" shape="1701.82,1367.11 1703.98,1360.87 1701.93,1359.58 1701.27,1358.62 1700.84,1357.46 1700.64,1356.09 1700.68,1354.51 1694.11,1353.88 1693.20,1355.95 1692.26,1356.54 1690.98,1356.85 1689.38,1356.86 1687.45,1356.58 1686.13,1363.04 1688.00,1363.81 1688.37,1364.36 1688.37,1365.02 1687.99,1365.80 1687.24,1366.69 1691.94,1371.33 1693.78,1369.63 1695.54,1368.32 1697.22,1367.42 1698.83,1366.92 1700.36,1366.81">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="31" type="priority" x="825.77" y="1460.63" incLanes="-227_0 -265_0 32_0" intLanes=":31_0_0 :31_6_0 :31_2_0 :31_3_0 :31_4_0 :31_5_0" shape="824.96,1472.11 831.40,1470.67 831.31,1468.71 831.63,1468.20 832.20,1468.01 833.02,1468.14 834.09,1468.59 837.09,1462.71 834.59,1461.33 832.53,1459.95 830.90,1458.59 829.72,1457.23 828.97,1455.89 828.66,1454.55 822.07,1455.01 822.36,1458.69 822.67,1461.41 823.03,1463.63 823.50,1465.84 824.13,1468.51">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="33" type="priority" x="939.43" y="981.43" incLanes="-59_0 -66_0 -62_0 -60_0 34_0" intLanes=":33_0_0 :33_1_0 :33_2_0 :33_20_0 :33_4_0 :33_5_0 :33_6_0 :33_7_0 :33_8_0 :33_9_0 :33_21_0 :33_22_0 :33_12_0 :33_13_0 :33_14_0 :33_15_0 :33_16_0 :33_17_0 :33_18_0 :33_19_0" shape="944.12,991.80 949.09,987.45 947.71,985.70 946.77,984.13 946.28,982.74 946.24,981.51 946.64,980.46 947.49,979.58 943.58,974.27 941.04,975.31 939.73,975.22 938.41,974.74 937.06,973.86 935.69,972.57 930.86,977.07 931.89,978.87 931.81,979.65 931.34,980.36 930.48,980.99 929.23,981.54 931.43,987.76 933.42,987.59 934.03,988.05 934.38,988.87 934.47,990.05 934.30,991.59 940.80,992.73 941.47,990.87 941.97,990.53 942.58,990.56 943.30,990.99">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="00000000011100000000" foes="11000110011111100000" cont="1"/>
        <request index="4"  response="00000000001000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000011000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01000000111000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011111000001100" foes="01100111111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000000000000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000000000111" foes="11001110000011101111" cont="1"/>
        <request index="11" response="00000000000000000110" foes="00111110000011000110" cont="1"/>
        <request index="12" response="00000000000000000100" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000111100001100" foes="01100000111110001100" cont="0"/>
        <request index="14" response="01000000111011111100" foes="11100000111011111100" cont="0"/>
        <request index="15" response="01000000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000100001000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111100001000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00000010011100001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000111110" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="377" type="priority" x="1887.94" y="1428.18" incLanes="-407_0 -413_0 -415_0 378_0" intLanes=":377_0_0 :377_1_0 :377_12_0 :377_3_0 :377_4_0 :377_5_0 :377_6_0 :377_7_0 :377_13_0 :377_9_0 :377_10_0 :377_11_0" shape="1888.38,1436.69 1894.33,1433.82 1893.81,1431.68 1894.03,1430.81 1894.56,1430.07 1895.42,1429.47 1896.60,1429.00 1894.67,1422.68 1892.50,1422.77 1891.68,1422.29 1891.06,1421.47 1890.62,1420.30 1890.37,1418.78 1883.80,1419.40 1883.59,1421.47 1883.14,1422.06 1882.45,1422.36 1881.54,1422.36 1880.40,1422.07 1878.23,1428.31 1880.55,1429.25 1882.62,1430.37 1884.44,1431.67 1886.00,1433.16 1887.32,1434.83">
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
    <junction id="383" type="dead_end" x="1707.83" y="1244.84" incLanes="384_0" intLanes="" shape="1707.83,1244.84 1704.55,1244.53 1707.83,1244.84"/>
    <junction id="389" type="priority" x="1602.59" y="1457.32" incLanes="390_0 392_0" intLanes=":389_0_0 :389_1_0" shape="1605.39,1459.18 1600.69,1454.55 1603.34,1460.60 1604.18,1460.20 1604.46,1460.03 1604.72,1459.83 1605.01,1459.56">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="39" type="priority" x="1086.39" y="1149.15" incLanes="56_0 59_0 40_0" intLanes=":39_0_0 :39_1_0 :39_2_0 :39_6_0 :39_4_0 :39_5_0" shape="1089.11,1155.19 1092.98,1149.84 1090.62,1148.10 1088.93,1146.73 1087.62,1145.51 1086.40,1144.19 1083.05,1140.32 1078.08,1144.67 1079.13,1146.49 1079.12,1147.27 1078.75,1147.95 1078.03,1148.54 1076.96,1149.04 1079.19,1155.25 1081.32,1154.58 1083.26,1154.17 1085.01,1154.03 1086.56,1154.15 1087.93,1154.54">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="898.20" y="1216.96" incLanes="5_0 -40_0 -34_0 -48_0 10_0" intLanes=":4_0_0 :4_1_0 :4_20_0 :4_21_0 :4_4_0 :4_5_0 :4_6_0 :4_7_0 :4_8_0 :4_9_0 :4_10_0 :4_11_0 :4_12_0 :4_13_0 :4_14_0 :4_22_0 :4_16_0 :4_17_0 :4_18_0 :4_19_0" shape="901.00,1225.98 906.23,1221.95 905.30,1219.85 905.46,1218.95 906.03,1218.13 907.03,1217.41 908.43,1216.78 906.20,1210.57 904.21,1210.73 903.61,1210.26 903.27,1209.41 903.19,1208.19 903.37,1206.60 896.87,1205.46 896.20,1207.31 895.71,1207.65 895.11,1207.60 894.41,1207.16 893.61,1206.33 888.55,1210.57 890.17,1212.78 891.30,1214.92 891.93,1217.01 892.07,1219.03 891.70,1220.98 890.84,1222.88 896.51,1226.26 897.92,1224.70 898.66,1224.47 899.42,1224.61 900.20,1225.11">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="00000111000000000000" foes="11101111110011100000" cont="1"/>
        <request index="3"  response="00000110000000000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="00000100000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00001100000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01111100010000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011010000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="00000010000000001000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000110000011111000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00001110000000100111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00111110000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000000000000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000000000000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="00000000000000000111" foes="11100000110001100111" cont="1"/>
        <request index="16" response="00000000000000000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110011100001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000111110" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="406" type="priority" x="1932.86" y="1521.22" incLanes="-966_0 407_0" intLanes=":406_0_0 :406_1_0" shape="1935.85,1524.06 1934.75,1517.55 1928.81,1520.42 1930.55,1522.81 1931.65,1523.56 1932.89,1524.02 1934.30,1524.19">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="412" type="priority" x="2107.29" y="1361.42" incLanes="-729_0 413_0" intLanes=":412_0_0 :412_1_0" shape="2110.93,1360.28 2104.49,1358.82 2106.42,1365.13 2108.55,1364.10 2109.38,1363.36 2110.05,1362.48 2110.57,1361.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="414" type="priority" x="1875.60" y="1297.29" incLanes="415_0 579_0 -438_0" intLanes=":414_0_0 :414_1_0 :414_2_0 :414_6_0 :414_4_0 :414_5_0" shape="1872.79,1302.60 1879.36,1301.98 1879.14,1298.89 1879.17,1296.60 1879.40,1294.71 1879.83,1292.84 1880.41,1290.58 1881.14,1287.55 1874.69,1286.12 1873.93,1287.95 1873.40,1288.29 1872.78,1288.23 1872.07,1287.79 1871.26,1286.96 1866.20,1291.20 1868.11,1293.34 1869.65,1294.94 1870.85,1296.33 1871.74,1297.85 1872.38,1299.83">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="427" type="priority" x="1369.75" y="1623.23" incLanes="443_0 428_0 433_0" intLanes=":427_0_0 :427_6_0 :427_2_0 :427_3_0 :427_4_0 :427_5_0" shape="1376.56,1620.28 1371.52,1616.02 1369.33,1617.32 1367.89,1617.42 1366.21,1617.16 1364.30,1616.52 1362.16,1615.52 1359.10,1621.37 1360.67,1622.61 1360.87,1623.23 1360.67,1623.84 1360.08,1624.46 1359.09,1625.08 1362.15,1630.93 1365.58,1629.17 1368.13,1627.84 1370.17,1626.61 1372.02,1625.16 1374.04,1623.16">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="437" type="priority" x="1784.91" y="1188.94" incLanes="438_0 -481_0 -469_0 -465_0 -549_0" intLanes=":437_0_0 :437_1_0 :437_2_0 :437_3_0 :437_4_0 :437_5_0 :437_20_0 :437_21_0 :437_8_0 :437_9_0 :437_10_0 :437_11_0 :437_12_0 :437_13_0 :437_14_0 :437_15_0 :437_16_0 :437_17_0 :437_18_0 :437_22_0" shape="1788.54,1198.41 1793.60,1194.18 1792.61,1192.39 1792.66,1191.69 1793.06,1191.11 1793.83,1190.67 1794.96,1190.35 1793.70,1183.87 1791.08,1183.82 1790.23,1183.29 1789.69,1182.43 1789.47,1181.22 1789.56,1179.68 1783.02,1178.75 1782.26,1180.59 1781.60,1180.91 1780.74,1180.82 1779.68,1180.34 1778.44,1179.46 1774.29,1184.59 1775.58,1186.08 1775.64,1186.68 1775.31,1187.18 1774.59,1187.59 1773.48,1187.91 1774.81,1194.37 1777.64,1193.98 1780.26,1194.02 1782.66,1194.48 1784.84,1195.36 1786.80,1196.68">
        <request index="0"  response="00000000000000100000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11110000000001100000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11100111000011100000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="11000110001111100000" foes="11000110001111100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="11110000000000000000" foes="11111100111000001110" cont="1"/>
        <request index="7"  response="01100000000000000000" foes="01100011111000001100" cont="1"/>
        <request index="8"  response="01000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="11000100000011110000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="11000100000011100111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00110100000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00100000000010000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01100000111110000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="11100000000001110000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="11100000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00000000000000110000" foes="00001100011001111110" cont="1"/>
    </junction>
    <junction id="447" type="priority" x="436.65" y="1500.10" incLanes="459_0 448_0 -556_0" intLanes=":447_0_0 :447_1_0 :447_2_0 :447_3_0 :447_4_0 :447_6_0" shape="446.03,1507.17 448.36,1500.99 446.68,1500.00 446.44,1499.46 446.60,1498.90 447.17,1498.31 448.15,1497.69 445.03,1491.87 442.14,1493.47 440.00,1494.70 438.22,1495.67 436.39,1496.50 434.09,1497.30 430.92,1498.21 432.61,1504.59 435.46,1504.00 437.61,1503.94 439.40,1504.32 441.18,1505.04 443.28,1506.02">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="451" type="priority" x="866.04" y="697.62" incLanes="-560_0 -564_0 452_0" intLanes=":451_0_0 :451_1_0 :451_2_0 :451_3_0 :451_4_0 :451_6_0" shape="872.84,700.89 872.80,694.29 870.01,693.93 868.87,693.47 867.91,692.82 867.11,691.99 866.48,690.97 860.55,693.85 861.49,695.88 862.09,697.45 862.40,698.81 862.50,700.21 862.44,701.90 862.28,704.15 868.86,704.61 869.42,702.55 869.99,701.83 870.74,701.31 871.69,701.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="464" type="priority" x="1637.89" y="1070.04" incLanes="-577_0 465_0 -576_0" intLanes=":464_0_0 :464_6_0 :464_2_0 :464_3_0 :464_4_0 :464_5_0" shape="1635.34,1081.75 1641.92,1081.33 1642.12,1079.39 1642.51,1078.96 1643.08,1078.90 1643.83,1079.19 1644.77,1079.85 1648.92,1074.72 1647.04,1072.72 1646.76,1071.90 1646.92,1071.20 1647.53,1070.62 1648.58,1070.17 1646.62,1063.86 1642.92,1065.41 1639.95,1067.54 1637.70,1070.23 1636.19,1073.50 1635.40,1077.34">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="468" type="priority" x="1809.33" y="1016.69" incLanes="-998_0 -972_0 576_0 469_0" intLanes=":468_0_0 :468_1_0 :468_2_0 :468_3_0 :468_4_0 :468_5_0 :468_6_0 :468_12_0 :468_13_0 :468_9_0 :468_10_0 :468_11_0" shape="1816.05,1023.76 1819.01,1017.86 1817.37,1016.59 1817.11,1015.90 1817.23,1015.16 1817.71,1014.39 1818.57,1013.59 1814.47,1008.41 1811.63,1010.64 1809.45,1012.22 1807.55,1013.37 1805.53,1014.29 1802.99,1015.19 1799.55,1016.28 1801.51,1022.58 1803.57,1022.36 1804.23,1022.68 1804.65,1023.29 1804.83,1024.18 1804.77,1025.36 1811.30,1026.28 1812.12,1023.97 1812.81,1023.36 1813.70,1023.13 1814.78,1023.26">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="010100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="1"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011010" foes="000110011110" cont="0"/>
    </junction>
    <junction id="47" type="priority" x="755.52" y="1046.59" incLanes="48_0 60_0 -858_0" intLanes=":47_0_0 :47_1_0 :47_2_0 :47_3_0 :47_4_0 :47_6_0" shape="758.61,1055.42 763.67,1051.18 762.66,1049.33 762.69,1048.55 763.06,1047.87 763.79,1047.28 764.87,1046.78 762.67,1040.56 759.25,1041.77 756.71,1042.73 754.69,1043.67 752.78,1044.83 750.62,1046.43 747.81,1048.72 752.03,1053.80 754.13,1052.84 755.21,1052.92 756.32,1053.38 757.46,1054.21">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="480" type="priority" x="1904.75" y="1165.68" incLanes="-732_0 481_0 -579_0" intLanes=":480_0_0 :480_1_0 :480_2_0 :480_6_0 :480_4_0 :480_5_0" shape="1911.15,1170.54 1912.64,1164.11 1909.00,1163.32 1906.26,1162.89 1903.97,1162.78 1901.67,1162.98 1898.92,1163.45 1895.26,1164.16 1896.52,1170.64 1898.60,1170.65 1899.25,1171.04 1899.62,1171.70 1899.73,1172.61 1899.58,1173.78 1906.02,1175.21 1907.14,1172.22 1907.92,1171.26 1908.85,1170.66 1909.93,1170.42">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="52" type="priority" x="1111.76" y="1535.10" incLanes="-85_0 -71_0 53_0 -73_0" intLanes=":52_0_0 :52_1_0 :52_2_0 :52_3_0 :52_4_0 :52_5_0 :52_6_0 :52_7_0 :52_8_0 :52_9_0 :52_12_0 :52_13_0" shape="1113.68,1545.69 1119.50,1542.57 1118.89,1540.66 1119.08,1540.03 1119.59,1539.62 1120.42,1539.44 1121.59,1539.47 1122.29,1532.91 1119.14,1532.14 1118.17,1531.49 1117.62,1530.68 1117.47,1529.69 1117.74,1528.52 1111.55,1526.21 1110.24,1529.66 1109.21,1532.19 1108.26,1534.23 1107.18,1536.21 1105.78,1538.56 1103.85,1541.71 1109.48,1545.15 1110.87,1543.69 1111.57,1543.58 1112.27,1543.87 1112.97,1544.57">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="1"/>
        <request index="11" response="000110000000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="54" type="priority" x="1392.57" y="1335.65" incLanes="-105_0 -89_0 -87_0 55_0" intLanes=":54_0_0 :54_1_0 :54_2_0 :54_3_0 :54_4_0 :54_12_0 :54_6_0 :54_7_0 :54_8_0 :54_9_0 :54_10_0 :54_13_0" shape="1392.03,1344.33 1398.28,1342.22 1398.01,1340.06 1398.31,1339.25 1398.90,1338.63 1399.79,1338.19 1400.97,1337.94 1400.16,1331.39 1396.31,1331.21 1394.56,1330.62 1392.92,1329.69 1391.39,1328.41 1389.98,1326.81 1384.73,1330.81 1385.66,1332.72 1385.60,1333.51 1385.20,1334.20 1384.46,1334.79 1383.37,1335.27 1385.47,1341.52 1388.44,1341.08 1389.63,1341.38 1390.62,1342.02 1391.42,1343.00">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="548" type="priority" x="1647.39" y="1217.09" incLanes="549_0 577_0" intLanes=":548_0_0 :548_1_0" shape="1651.76,1219.57 1650.44,1213.10 1643.85,1213.53 1644.21,1215.79 1644.95,1217.56 1646.07,1218.82 1647.58,1219.57 1649.48,1219.82">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="555" type="priority" x="333.97" y="1527.35" incLanes="-590_0 556_0 -604_0 -600_0" intLanes=":555_0_0 :555_1_0 :555_12_0 :555_3_0 :555_4_0 :555_5_0 :555_6_0 :555_7_0 :555_13_0 :555_9_0 :555_10_0 :555_11_0" shape="333.93,1535.81 340.02,1533.26 339.59,1531.10 339.83,1530.24 340.36,1529.53 341.20,1528.96 342.34,1528.55 340.65,1522.17 337.67,1522.15 336.34,1521.49 335.12,1520.41 334.01,1518.88 333.01,1516.93 326.96,1519.58 327.42,1521.55 327.18,1522.19 326.63,1522.59 325.77,1522.75 324.61,1522.68 323.67,1529.21 326.17,1529.71 328.36,1530.45 330.22,1531.43 331.77,1532.65 333.01,1534.11">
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
    <junction id="559" type="priority" x="1067.76" y="696.69" incLanes="566_0 -612_0 560_0" intLanes=":559_0_0 :559_1_0 :559_2_0 :559_6_0 :559_4_0 :559_5_0" shape="1065.70,703.24 1072.17,701.95 1071.91,699.14 1072.02,697.88 1072.30,696.70 1072.75,695.61 1073.36,694.62 1068.03,690.73 1066.46,692.21 1065.48,692.74 1064.36,693.11 1063.11,693.34 1061.73,693.42 1061.76,700.02 1063.66,700.37 1064.39,700.82 1064.98,701.44 1065.41,702.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="563" type="priority" x="757.40" y="473.78" incLanes="564_0 -618_0 -614_0 -620_0" intLanes=":563_0_0 :563_1_0 :563_2_0 :563_3_0 :563_4_0 :563_12_0 :563_6_0 :563_7_0 :563_8_0 :563_9_0 :563_10_0 :563_13_0" shape="758.33,483.27 764.27,480.38 763.47,478.41 763.04,476.54 762.98,474.78 763.28,473.11 763.96,471.55 765.00,470.10 760.03,465.75 758.28,467.09 757.40,467.26 756.52,467.09 755.65,466.59 754.77,465.75 749.80,470.09 751.13,472.63 751.20,473.97 750.86,475.36 750.13,476.80 748.99,478.28 753.93,482.66 755.60,481.40 756.36,481.32 757.07,481.60 757.72,482.25">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="589" type="priority" x="412.61" y="1715.74" incLanes="627_0 590_0 -645_0" intLanes=":589_0_0 :589_6_0 :589_2_0 :589_3_0 :589_4_0 :589_5_0" shape="421.18,1713.43 417.22,1708.15 415.27,1709.08 414.44,1709.03 413.69,1708.65 413.04,1707.92 412.48,1706.86 406.39,1709.40 407.12,1711.37 407.59,1713.19 407.81,1714.86 407.78,1716.39 407.50,1717.77 406.97,1719.00 412.72,1722.25 414.05,1720.00 415.16,1718.41 416.25,1717.22 417.48,1716.17 419.07,1714.99">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="599" type="priority" x="172.50" y="1504.24" incLanes="-652_0 600_0 -646_0 -656_0 -650_0 -688_0" intLanes=":599_0_0 :599_1_0 :599_2_0 :599_30_0 :599_31_0 :599_5_0 :599_6_0 :599_7_0 :599_8_0 :599_9_0 :599_10_0 :599_11_0 :599_12_0 :599_13_0 :599_14_0 :599_15_0 :599_16_0 :599_17_0 :599_32_0 :599_33_0 :599_20_0 :599_21_0 :599_22_0 :599_23_0 :599_24_0 :599_25_0 :599_26_0 :599_27_0 :599_28_0 :599_29_0" shape="171.34,1515.87 177.83,1514.64 177.93,1511.15 178.67,1510.03 179.87,1509.33 181.54,1509.04 183.66,1509.17 184.59,1502.64 182.74,1502.05 182.41,1501.60 182.47,1501.04 182.93,1500.37 183.78,1499.61 179.72,1494.41 177.51,1495.68 176.74,1495.73 176.18,1495.38 175.85,1494.64 175.73,1493.51 169.13,1493.55 168.74,1496.69 168.22,1497.65 167.50,1498.21 166.56,1498.35 165.42,1498.09 163.13,1504.28 164.87,1505.68 165.06,1506.69 164.81,1507.90 164.10,1509.33 162.94,1510.96 168.11,1515.07 169.58,1513.77 170.16,1513.70 170.65,1514.03 171.05,1514.75">
        <request index="0"  response="000000000000000000000000000000" foes="000001000001000001000001000000" cont="0"/>
        <request index="1"  response="000000000000000000000000000000" foes="111111000011000011000011000000" cont="0"/>
        <request index="2"  response="000000000000000000000000000000" foes="111100111111000111000111000000" cont="0"/>
        <request index="3"  response="000000000001111000000000000000" foes="111000111001111111001111000000" cont="1"/>
        <request index="4"  response="000000000000110000000000000000" foes="110000110000110000111111000000" cont="1"/>
        <request index="5"  response="000000000000100000000000000000" foes="100000100000100000100000000000" cont="0"/>
        <request index="6"  response="000000000001100001000000011111" foes="100001100001100001100000011111" cont="0"/>
        <request index="7"  response="001000000011100000000000011110" foes="011111100011100011100000011110" cont="0"/>
        <request index="8"  response="011100011111100001000000011100" foes="011100011111100111100000011100" cont="0"/>
        <request index="9"  response="011000011000011001000000011000" foes="011000011000011111100000011000" cont="0"/>
        <request index="10" response="000000010000010000000000010000" foes="010000010000010000000000010000" cont="0"/>
        <request index="11" response="000000010000110000001111110000" foes="110000110000110000001111110000" cont="0"/>
        <request index="12" response="000000000001110000000010001111" foes="110001110001110000001111001111" cont="0"/>
        <request index="13" response="011110010011110000001110001110" foes="011111110011110000001110001110" cont="0"/>
        <request index="14" response="001100001111110000001100001100" foes="001100001111110000001100001100" cont="0"/>
        <request index="15" response="000000000000000000000000000000" foes="001000001000000000001000001000" cont="0"/>
        <request index="16" response="000000000000000000000000000000" foes="011000011000000111111000011000" cont="0"/>
        <request index="17" response="000000000000000000000000000000" foes="111000111000000111100111111000" cont="0"/>
        <request index="18" response="000000000000000000000000000111" foes="111001111000000111000111001111" cont="1"/>
        <request index="19" response="000000000000000000000000000110" foes="000111111000000110000110000110" cont="1"/>
        <request index="20" response="000000000000000000000000000100" foes="000100000000000100000100000100" cont="0"/>
        <request index="21" response="001000000011111000000000001100" foes="001100000011111100001100001100" cont="0"/>
        <request index="22" response="000000000011110001000000011100" foes="011100000011110011111100011100" cont="0"/>
        <request index="23" response="001000000011100011100011111100" foes="111100000011100011100011111100" cont="0"/>
        <request index="24" response="001000000011000011000011000011" foes="111100000011000011000011000011" cont="0"/>
        <request index="25" response="000000000010000000000010000010" foes="000000000010000010000010000010" cont="0"/>
        <request index="26" response="000001111110000000000010000110" foes="000001111110000110000110000110" cont="0"/>
        <request index="27" response="000000010001111000000000001110" foes="000001111001111110001110001110" cont="0"/>
        <request index="28" response="000001110001110001110010011110" foes="000001110001110011111110011110" cont="0"/>
        <request index="29" response="000001100001100001100001111110" foes="000001100001100001100001111110" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="1156.61" y="1415.10" incLanes="-55_0 -49_0 7_0 -53_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_12_0 :6_6_0 :6_7_0 :6_8_0 :6_9_0 :6_10_0 :6_13_0" shape="1167.24,1415.00 1165.14,1408.75 1163.14,1409.03 1162.55,1408.74 1162.22,1408.16 1162.16,1407.30 1162.36,1406.16 1155.98,1404.48 1154.72,1407.57 1153.91,1408.48 1153.00,1408.96 1151.97,1409.02 1150.83,1408.65 1147.96,1414.60 1150.30,1416.22 1150.99,1417.16 1151.34,1418.19 1151.36,1419.31 1151.06,1420.52 1157.24,1422.83 1159.20,1419.69 1160.70,1418.32 1162.53,1417.08 1164.72,1415.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="603" type="priority" x="285.20" y="1416.09" incLanes="604_0 646_0" intLanes=":603_0_0 :603_1_0" shape="283.89,1421.31 289.93,1418.66 288.70,1416.43 287.29,1414.92 285.70,1414.13 283.92,1414.07 281.96,1414.73 279.82,1416.11">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="61" type="priority" x="852.72" y="888.33" incLanes="62_0 -452_0" intLanes=":61_0_0 :61_1_0" shape="851.29,891.63 856.12,887.13 849.53,886.67 849.64,888.50 849.87,889.34 850.22,890.15 850.69,890.91">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="611" type="priority" x="1200.68" y="514.42" incLanes="-693_0 -699_0 612_0" intLanes=":611_0_0 :611_6_0 :611_2_0 :611_3_0 :611_4_0 :611_5_0" shape="1206.85,515.85 1204.77,509.58 1202.03,509.95 1200.50,509.78 1198.87,509.38 1197.14,508.74 1195.31,507.86 1192.22,513.69 1193.93,515.09 1194.29,515.90 1194.32,516.79 1194.03,517.75 1193.41,518.79 1198.74,522.68 1200.07,520.80 1201.11,519.38 1202.08,518.29 1203.20,517.41 1204.72,516.64">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="613" type="dead_end" x="672.72" y="376.67" incLanes="614_0" intLanes="" shape="672.72,376.67 670.23,378.84 672.72,376.67"/>
    <junction id="617" type="priority" x="913.85" y="294.82" incLanes="-701_0 -715_0 -705_0 618_0" intLanes=":617_0_0 :617_1_0 :617_12_0 :617_3_0 :617_4_0 :617_5_0 :617_6_0 :617_7_0 :617_13_0 :617_9_0 :617_10_0 :617_11_0" shape="915.85,303.44 921.26,299.66 920.10,297.23 920.04,296.17 920.31,295.20 920.91,294.32 921.86,293.55 918.27,288.01 916.05,288.93 915.04,288.92 914.11,288.60 913.24,287.97 912.44,287.03 907.03,290.80 908.08,293.38 908.08,294.70 907.72,296.06 907.02,297.43 905.96,298.83 910.93,303.18 912.64,301.87 913.47,301.74 914.29,301.96 915.08,302.53">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="619" type="dead_end" x="677.29" y="564.02" incLanes="620_0" intLanes="" shape="677.29,564.02 679.76,566.21 677.29,564.02"/>
    <junction id="644" type="priority" x="345.11" y="1835.09" incLanes="-745_0 645_0 -739_0 -751_0" intLanes=":644_0_0 :644_1_0 :644_12_0 :644_3_0 :644_4_0 :644_5_0 :644_6_0 :644_7_0 :644_13_0 :644_9_0 :644_10_0 :644_11_0" shape="349.07,1846.02 354.38,1842.10 352.84,1839.72 351.78,1837.42 351.20,1835.19 351.11,1833.04 351.49,1830.97 352.36,1828.97 346.61,1825.72 345.24,1827.31 344.51,1827.55 343.76,1827.43 342.97,1826.94 342.15,1826.08 336.99,1830.19 338.32,1832.19 339.27,1834.39 339.85,1836.79 340.06,1839.39 339.90,1842.19 339.36,1845.19 345.78,1846.69 346.55,1844.89 347.06,1844.58 347.65,1844.66 348.32,1845.14">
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
    <junction id="649" type="priority" x="46.65" y="1457.58" incLanes="650_0 -753_0" intLanes=":649_0_0 :649_1_0" shape="49.08,1462.00 51.37,1455.81 49.14,1455.20 47.22,1455.16 45.61,1455.68 44.30,1456.76 43.31,1458.41 42.62,1460.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="65" type="priority" x="1100.70" y="862.59" incLanes="-566_0 66_0" intLanes=":65_0_0 :65_1_0" shape="1103.53,859.89 1097.06,861.18 1100.97,866.49 1102.76,864.65 1103.30,863.60 1103.61,862.45 1103.69,861.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="651" type="priority" x="200.80" y="1653.83" incLanes="739_0 652_0 -755_0 -833_0" intLanes=":651_0_0 :651_1_0 :651_2_0 :651_3_0 :651_4_0 :651_12_0 :651_6_0 :651_7_0 :651_8_0 :651_9_0 :651_10_0 :651_13_0" shape="205.07,1664.49 210.23,1660.38 207.99,1657.63 206.32,1655.53 205.08,1653.70 204.14,1651.73 203.37,1649.22 202.63,1645.77 196.15,1647.00 196.01,1649.24 195.47,1650.08 194.61,1650.73 193.44,1651.19 191.95,1651.46 192.65,1658.02 194.71,1658.49 195.30,1659.28 195.59,1660.45 195.59,1661.99 195.29,1663.91 201.75,1665.28 202.48,1663.45 202.99,1663.12 203.59,1663.19 204.28,1663.65">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110000110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="655" type="dead_end" x="170.99" y="1281.71" incLanes="656_0" intLanes="" shape="170.99,1281.71 167.69,1281.73 170.99,1281.71"/>
    <junction id="687" type="dead_end" x="84.64" y="1614.78" incLanes="688_0" intLanes="" shape="84.64,1614.78 87.22,1616.84 84.64,1614.78"/>
    <junction id="692" type="priority" x="1312.75" y="477.11" incLanes="-841_0 693_0 -843_0" intLanes=":692_0_0 :692_1_0 :692_2_0 :692_6_0 :692_4_0 :692_5_0" shape="1319.59,482.60 1321.48,476.27 1317.69,475.21 1314.79,474.61 1312.33,474.48 1309.87,474.81 1306.99,475.58 1303.24,476.80 1305.33,483.07 1307.40,482.81 1308.10,483.12 1308.58,483.72 1308.82,484.61 1308.85,485.79 1315.43,486.25 1316.04,483.71 1316.64,482.94 1317.43,482.50 1318.41,482.38">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="698" type="priority" x="989.38" y="402.84" incLanes="699_0 701_0" intLanes=":698_0_0 :698_1_0" shape="988.54,406.13 991.63,400.29 986.22,404.07 986.91,405.01 987.20,405.30 987.53,405.55 987.96,405.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="70" type="priority" x="1224.64" y="1547.16" incLanes="-428_0 71_0" intLanes=":70_0_0 :70_1_0" shape="1223.66,1550.37 1226.72,1544.53 1225.90,1544.12 1225.59,1544.00 1225.28,1543.93 1224.89,1543.87 1224.36,1543.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="704" type="priority" x="792.28" y="120.37" incLanes="705_0 -847_0 -849_0" intLanes=":704_0_0 :704_6_0 :704_2_0 :704_3_0 :704_4_0 :704_5_0" shape="793.67,128.13 799.08,124.36 798.19,122.31 798.19,121.37 798.50,120.47 799.10,119.63 800.01,118.83 796.14,113.49 793.34,115.06 792.00,115.46 790.70,115.61 789.43,115.50 788.20,115.13 785.69,121.23 787.77,122.14 789.26,122.95 790.38,123.81 791.34,124.87 792.37,126.26">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="714" type="priority" x="1079.18" y="187.40" incLanes="-853_0 715_0" intLanes=":714_0_0 :714_1_0" shape="1078.69,191.65 1083.45,187.07 1080.84,185.22 1079.47,184.87 1078.06,184.90 1076.60,185.32 1075.10,186.11">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="72" type="priority" x="1017.96" y="1688.46" incLanes="-112_0 73_0 -120_0 -118_0 -116_0" intLanes=":72_0_0 :72_1_0 :72_2_0 :72_3_0 :72_4_0 :72_5_0 :72_6_0 :72_20_0 :72_8_0 :72_9_0 :72_10_0 :72_11_0 :72_12_0 :72_13_0 :72_21_0 :72_22_0 :72_16_0 :72_17_0 :72_18_0 :72_19_0" shape="1026.73,1692.76 1027.46,1686.20 1025.48,1685.58 1025.00,1685.02 1024.86,1684.29 1025.05,1683.40 1025.57,1682.35 1019.94,1678.90 1017.73,1681.32 1016.48,1681.85 1015.13,1681.95 1013.69,1681.59 1012.15,1680.80 1008.58,1686.35 1009.97,1687.87 1010.02,1688.69 1009.64,1689.55 1008.84,1690.46 1007.61,1691.40 1011.27,1696.89 1013.11,1696.10 1013.75,1696.23 1014.21,1696.70 1014.47,1697.51 1014.55,1698.67 1021.15,1698.74 1021.33,1696.75 1021.80,1695.15 1022.58,1693.95 1023.66,1693.15 1025.04,1692.76">
        <request index="0"  response="00001000000000100000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11111000000001100000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="01000111000011100000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="11000110011111100000" foes="11000110011111100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="00000011000000000000" foes="01100111111000001100" cont="1"/>
        <request index="8"  response="01000010000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000110000011110000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="01001110000011100111" foes="11001110000011101111" cont="0"/>
        <request index="11" response="00111110000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000000000000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000000011110000" foes="11100000111011111100" cont="1"/>
        <request index="15" response="00000000000001100000" foes="11100000110001100011" cont="1"/>
        <request index="16" response="00000000000001000000" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000011000100" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110001011000000" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000110100" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="728" type="priority" x="2139.52" y="1219.72" incLanes="-969_0 732_0 729_0" intLanes=":728_0_0 :728_6_0 :728_2_0 :728_3_0 :728_4_0 :728_5_0" shape="2145.85,1216.81 2140.58,1212.84 2138.69,1214.48 2137.52,1214.94 2136.22,1215.15 2134.76,1215.13 2133.17,1214.87 2131.69,1221.30 2133.75,1222.23 2134.38,1222.94 2134.75,1223.82 2134.85,1224.87 2134.69,1226.08 2141.12,1227.55 2141.68,1225.09 2142.14,1223.26 2142.65,1221.79 2143.34,1220.40 2144.36,1218.83">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="744" type="priority" x="418.79" y="1935.03" incLanes="-1007_0 745_0 -1005_0" intLanes=":744_0_0 :744_6_0 :744_2_0 :744_3_0 :744_4_0 :744_5_0" shape="426.57,1933.82 422.91,1928.32 420.73,1929.11 419.67,1928.98 418.63,1928.50 417.61,1927.67 416.60,1926.50 411.29,1930.42 412.20,1932.38 412.15,1933.23 411.77,1933.98 411.05,1934.65 409.99,1935.22 412.60,1941.28 415.70,1939.95 417.99,1938.93 419.84,1938.02 421.63,1937.01 423.75,1935.68">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="750" type="priority" x="310.88" y="1981.42" incLanes="1005_0 751_0" intLanes=":750_0_0 :750_1_0" shape="318.19,1981.87 315.59,1975.80 309.16,1974.30 308.58,1978.05 308.84,1980.80 309.93,1982.56 311.85,1983.32 314.61,1983.09">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="752" type="priority" x="0.00" y="1675.27" incLanes="755_0 753_0" intLanes=":752_0_0 :752_1_0" shape="4.88,1678.07 4.18,1671.50 -2.27,1670.12 -2.60,1672.82 -2.33,1674.96 -1.44,1676.56 0.06,1677.61 2.17,1678.11">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="1203.95" y="1234.28" incLanes="-56_0 9_0 49_0" intLanes=":8_0_0 :8_6_0 :8_2_0 :8_3_0 :8_4_0 :8_5_0" shape="1198.09,1225.96 1194.22,1231.31 1195.48,1232.86 1195.43,1233.63 1194.93,1234.40 1193.98,1235.16 1192.58,1235.92 1195.36,1241.90 1197.26,1241.40 1197.83,1241.61 1198.13,1242.13 1198.18,1242.95 1197.97,1244.09 1204.36,1245.76 1205.12,1241.65 1205.16,1237.86 1204.47,1234.40 1203.07,1231.26 1200.94,1228.45">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="832" type="dead_end" x="160.16" y="1845.63" incLanes="833_0" intLanes="" shape="160.16,1845.63 163.38,1846.32 160.16,1845.63"/>
    <junction id="837" type="priority" x="628.95" y="1151.97" incLanes="838_0 858_0" intLanes=":837_0_0 :837_1_0" shape="625.74,1153.78 632.33,1153.45 628.11,1148.38 626.72,1149.92 626.25,1150.79 625.93,1151.72 625.76,1152.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="84" type="priority" x="1205.06" y="1709.40" incLanes="-433_0 85_0 112_0" intLanes=":84_0_0 :84_6_0 :84_2_0 :84_3_0 :84_4_0 :84_5_0" shape="1213.03,1708.96 1209.97,1703.11 1207.63,1703.45 1206.48,1702.95 1205.35,1702.01 1204.23,1700.62 1203.12,1698.78 1197.30,1701.90 1197.90,1703.81 1197.72,1704.43 1197.21,1704.83 1196.37,1705.02 1195.21,1704.98 1194.48,1711.54 1198.51,1712.01 1201.58,1712.30 1204.13,1712.27 1206.60,1711.79 1209.42,1710.73">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="840" type="dead_end" x="1412.51" y="506.86" incLanes="841_0" intLanes="" shape="1412.51,506.86 1413.45,503.70 1412.51,506.86"/>
    <junction id="842" type="dead_end" x="1300.28" y="657.68" incLanes="843_0" intLanes="" shape="1300.28,657.68 1303.58,657.91 1300.28,657.68"/>
    <junction id="846" type="dead_end" x="958.08" y="0.00" incLanes="847_0" intLanes="" shape="958.08,0.00 956.14,-2.67 958.08,0.00"/>
    <junction id="848" type="dead_end" x="572.17" y="29.95" incLanes="849_0" intLanes="" shape="572.17,29.95 570.91,33.00 572.17,29.95"/>
    <junction id="852" type="dead_end" x="1152.23" y="263.16" incLanes="853_0" intLanes="" shape="1152.23,263.16 1154.61,260.87 1152.23,263.16"/>
    <junction id="86" type="dead_end" x="1287.91" y="1198.54" incLanes="87_0" intLanes="" shape="1287.91,1198.54 1285.28,1200.54 1287.91,1198.54"/>
    <junction id="88" type="priority" x="1502.17" y="1322.13" incLanes="-261_0 89_0" intLanes=":88_0_0 :88_1_0" shape="1502.04,1325.47 1503.36,1319.00 1502.58,1318.85 1502.30,1318.83 1502.02,1318.83 1501.68,1318.86 1501.23,1318.92">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="965" type="dead_end" x="2149.83" y="1484.67" incLanes="966_0" intLanes="" shape="2149.83,1484.67 2149.28,1481.42 2149.83,1484.67"/>
    <junction id="968" type="dead_end" x="2242.60" y="1083.04" incLanes="969_0" intLanes="" shape="2242.60,1083.04 2239.96,1081.05 2242.60,1083.04"/>
    <junction id="971" type="dead_end" x="1935.39" y="916.90" incLanes="972_0" intLanes="" shape="1935.39,916.90 1933.34,914.31 1935.39,916.90"/>
    <junction id="997" type="dead_end" x="1918.12" y="1071.34" incLanes="998_0" intLanes="" shape="1918.12,1071.34 1919.60,1068.39 1918.12,1071.34"/>

    <junction id=":1_12_0" type="internal" x="992.79" y="1332.69" incLanes=":1_5_0 -3_0" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0"/>
    <junction id=":1_13_0" type="internal" x="982.55" y="1333.56" incLanes=":1_11_0 -9_0" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0"/>
    <junction id=":104_6_0" type="internal" x="1459.27" y="1521.27" incLanes=":104_1_0 -443_0" intLanes=":104_3_0 :104_4_0 :104_5_0"/>
    <junction id=":11_12_0" type="internal" x="641.02" y="1387.46" incLanes=":11_5_0 402_0" intLanes=":11_1_0 :11_2_0 :11_7_0 :11_8_0 :11_9_0 :11_10_0"/>
    <junction id=":11_13_0" type="internal" x="639.50" y="1395.95" incLanes=":11_11_0 -838_0" intLanes=":11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_7_0 :11_8_0"/>
    <junction id=":119_20_0" type="internal" x="852.81" y="1578.85" incLanes=":119_11_0 234_0" intLanes=":119_1_0 :119_2_0 :119_6_0 :119_7_0 :119_13_0 :119_14_0 :119_15_0 :119_16_0 :119_17_0"/>
    <junction id=":119_21_0" type="internal" x="850.98" y="1586.98" incLanes=":119_18_0 227_0" intLanes=":119_1_0 :119_2_0 :119_3_0 :119_6_0 :119_7_0 :119_8_0 :119_9_0 :119_10_0 :119_13_0 :119_14_0 :119_15_0"/>
    <junction id=":119_22_0" type="internal" x="850.93" y="1587.48" incLanes=":119_19_0 227_0" intLanes=":119_1_0 :119_2_0 :119_3_0 :119_4_0 :119_5_0 :119_9_0 :119_10_0 :119_14_0 :119_15_0"/>
    <junction id=":2_12_0" type="internal" x="823.51" y="1351.95" incLanes=":2_5_0 -12_0" intLanes=":2_1_0 :2_2_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0"/>
    <junction id=":2_13_0" type="internal" x="814.69" y="1351.39" incLanes=":2_11_0 3_0" intLanes=":2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_7_0 :2_8_0"/>
    <junction id=":256_12_0" type="internal" x="614.88" y="1567.12" incLanes=":256_2_0 -459_0" intLanes=":256_4_0 :256_5_0 :256_6_0 :256_7_0 :256_10_0 :256_11_0"/>
    <junction id=":256_13_0" type="internal" x="607.09" y="1563.28" incLanes=":256_8_0 257_0" intLanes=":256_0_0 :256_1_0 :256_4_0 :256_5_0 :256_10_0 :256_11_0"/>
    <junction id=":260_12_0" type="internal" x="1699.08" y="1363.78" incLanes=":260_2_0 261_0" intLanes=":260_4_0 :260_5_0 :260_6_0 :260_7_0 :260_10_0 :260_11_0"/>
    <junction id=":260_13_0" type="internal" x="1692.17" y="1359.93" incLanes=":260_8_0 -378_0" intLanes=":260_0_0 :260_1_0 :260_4_0 :260_5_0 :260_10_0 :260_11_0"/>
    <junction id=":31_6_0" type="internal" x="825.99" y="1465.96" incLanes=":31_1_0 32_0" intLanes=":31_3_0 :31_4_0 :31_5_0"/>
    <junction id=":33_20_0" type="internal" x="942.14" y="986.07" incLanes=":33_3_0 -62_0" intLanes=":33_5_0 :33_6_0 :33_7_0 :33_8_0 :33_9_0 :33_13_0 :33_14_0 :33_18_0 :33_19_0"/>
    <junction id=":33_21_0" type="internal" x="937.52" y="978.15" incLanes=":33_10_0 -59_0" intLanes=":33_0_0 :33_1_0 :33_2_0 :33_5_0 :33_6_0 :33_7_0 :33_13_0 :33_14_0 :33_15_0 :33_18_0 :33_19_0"/>
    <junction id=":33_22_0" type="internal" x="937.20" y="977.65" incLanes=":33_11_0 -59_0" intLanes=":33_1_0 :33_2_0 :33_6_0 :33_7_0 :33_13_0 :33_14_0 :33_15_0 :33_16_0 :33_17_0"/>
    <junction id=":377_12_0" type="internal" x="1888.70" y="1431.25" incLanes=":377_2_0 -415_0" intLanes=":377_4_0 :377_5_0 :377_6_0 :377_7_0 :377_10_0 :377_11_0"/>
    <junction id=":377_13_0" type="internal" x="1888.55" y="1423.06" incLanes=":377_8_0 -407_0" intLanes=":377_0_0 :377_1_0 :377_4_0 :377_5_0 :377_10_0 :377_11_0"/>
    <junction id=":39_6_0" type="internal" x="1084.31" y="1145.24" incLanes=":39_3_0 56_0" intLanes=":39_0_0 :39_1_0 :39_5_0"/>
    <junction id=":4_20_0" type="internal" x="899.80" y="1220.71" incLanes=":4_2_0 -48_0" intLanes=":4_5_0 :4_6_0 :4_7_0 :4_10_0 :4_11_0 :4_12_0 :4_13_0 :4_14_0 :4_17_0 :4_18_0 :4_19_0"/>
    <junction id=":4_21_0" type="internal" x="900.18" y="1221.13" incLanes=":4_3_0 -48_0" intLanes=":4_5_0 :4_6_0 :4_7_0 :4_8_0 :4_9_0 :4_13_0 :4_14_0 :4_18_0 :4_19_0"/>
    <junction id=":4_22_0" type="internal" x="895.15" y="1212.93" incLanes=":4_15_0 5_0" intLanes=":4_0_0 :4_1_0 :4_5_0 :4_6_0 :4_10_0 :4_11_0 :4_17_0 :4_18_0 :4_19_0"/>
    <junction id=":414_6_0" type="internal" x="1877.74" y="1292.23" incLanes=":414_3_0 415_0" intLanes=":414_0_0 :414_1_0 :414_5_0"/>
    <junction id=":427_6_0" type="internal" x="1371.92" y="1621.67" incLanes=":427_1_0 433_0" intLanes=":427_3_0 :427_4_0 :427_5_0"/>
    <junction id=":437_20_0" type="internal" x="1789.22" y="1189.07" incLanes=":437_6_0 -549_0" intLanes=":437_1_0 :437_2_0 :437_3_0 :437_9_0 :437_10_0 :437_11_0 :437_14_0 :437_15_0 :437_16_0 :437_17_0 :437_18_0"/>
    <junction id=":437_21_0" type="internal" x="1789.78" y="1188.96" incLanes=":437_7_0 -549_0" intLanes=":437_2_0 :437_3_0 :437_9_0 :437_10_0 :437_11_0 :437_12_0 :437_13_0 :437_17_0 :437_18_0"/>
    <junction id=":437_22_0" type="internal" x="1779.87" y="1189.57" incLanes=":437_19_0 -481_0" intLanes=":437_1_0 :437_2_0 :437_3_0 :437_4_0 :437_5_0 :437_9_0 :437_10_0 :437_14_0 :437_15_0"/>
    <junction id=":447_6_0" type="internal" x="434.69" y="1499.50" incLanes=":447_5_0 448_0" intLanes=":447_1_0 :447_2_0 :447_3_0"/>
    <junction id=":451_6_0" type="internal" x="864.70" y="700.63" incLanes=":451_5_0 -564_0" intLanes=":451_1_0 :451_2_0 :451_3_0"/>
    <junction id=":464_6_0" type="internal" x="1638.83" y="1073.20" incLanes=":464_1_0 -576_0" intLanes=":464_3_0 :464_4_0 :464_5_0"/>
    <junction id=":468_12_0" type="internal" x="1803.82" y="1017.22" incLanes=":468_7_0 -972_0" intLanes=":468_2_0 :468_3_0 :468_4_0 :468_5_0 :468_10_0 :468_11_0"/>
    <junction id=":468_13_0" type="internal" x="1803.79" y="1017.23" incLanes=":468_8_0 -972_0" intLanes=":468_0_0 :468_1_0 :468_4_0 :468_5_0 :468_10_0 :468_11_0"/>
    <junction id=":47_6_0" type="internal" x="752.77" y="1047.95" incLanes=":47_5_0 60_0" intLanes=":47_1_0 :47_2_0 :47_3_0"/>
    <junction id=":480_6_0" type="internal" x="1900.83" y="1165.73" incLanes=":480_3_0 -732_0" intLanes=":480_0_0 :480_1_0 :480_5_0"/>
    <junction id=":52_12_0" type="internal" x="1108.28" y="1538.79" incLanes=":52_10_0 53_0" intLanes=":52_1_0 :52_2_0 :52_5_0 :52_6_0 :52_7_0 :52_8_0"/>
    <junction id=":52_13_0" type="internal" x="1108.16" y="1539.02" incLanes=":52_11_0 53_0" intLanes=":52_1_0 :52_2_0 :52_3_0 :52_4_0 :52_7_0 :52_8_0"/>
    <junction id=":54_12_0" type="internal" x="1396.40" y="1335.86" incLanes=":54_5_0 55_0" intLanes=":54_1_0 :54_2_0 :54_7_0 :54_8_0 :54_9_0 :54_10_0"/>
    <junction id=":54_13_0" type="internal" x="1388.87" y="1336.85" incLanes=":54_11_0 -89_0" intLanes=":54_1_0 :54_2_0 :54_3_0 :54_4_0 :54_7_0 :54_8_0"/>
    <junction id=":555_12_0" type="internal" x="334.40" y="1531.11" incLanes=":555_2_0 -604_0" intLanes=":555_4_0 :555_5_0 :555_6_0 :555_7_0 :555_10_0 :555_11_0"/>
    <junction id=":555_13_0" type="internal" x="332.96" y="1522.65" incLanes=":555_8_0 -590_0" intLanes=":555_0_0 :555_1_0 :555_4_0 :555_5_0 :555_10_0 :555_11_0"/>
    <junction id=":559_6_0" type="internal" x="1070.10" y="695.70" incLanes=":559_3_0 566_0" intLanes=":559_0_0 :559_1_0 :559_5_0"/>
    <junction id=":563_12_0" type="internal" x="760.40" y="471.79" incLanes=":563_5_0 -620_0" intLanes=":563_1_0 :563_2_0 :563_7_0 :563_8_0 :563_9_0 :563_10_0"/>
    <junction id=":563_13_0" type="internal" x="753.85" y="476.28" incLanes=":563_11_0 -618_0" intLanes=":563_1_0 :563_2_0 :563_3_0 :563_4_0 :563_7_0 :563_8_0"/>
    <junction id=":589_6_0" type="internal" x="416.47" y="1714.15" incLanes=":589_1_0 -645_0" intLanes=":589_3_0 :589_4_0 :589_5_0"/>
    <junction id=":599_30_0" type="internal" x="172.76" y="1509.11" incLanes=":599_3_0 -656_0" intLanes=":599_6_0 :599_7_0 :599_8_0 :599_9_0 :599_12_0 :599_13_0 :599_14_0 :599_15_0 :599_16_0 :599_17_0 :599_21_0 :599_22_0 :599_23_0 :599_27_0 :599_28_0 :599_29_0"/>
    <junction id=":599_31_0" type="internal" x="172.73" y="1509.87" incLanes=":599_4_0 -656_0" intLanes=":599_6_0 :599_7_0 :599_8_0 :599_9_0 :599_10_0 :599_11_0 :599_16_0 :599_17_0 :599_22_0 :599_23_0 :599_28_0 :599_29_0"/>
    <junction id=":599_32_0" type="internal" x="173.50" y="1497.55" incLanes=":599_18_0 -652_0" intLanes=":599_0_0 :599_1_0 :599_2_0 :599_6_0 :599_7_0 :599_8_0 :599_12_0 :599_13_0 :599_14_0 :599_21_0 :599_22_0 :599_23_0 :599_24_0 :599_27_0 :599_28_0 :599_29_0"/>
    <junction id=":599_33_0" type="internal" x="173.54" y="1498.31" incLanes=":599_19_0 -652_0" intLanes=":599_1_0 :599_2_0 :599_7_0 :599_8_0 :599_13_0 :599_14_0 :599_21_0 :599_22_0 :599_23_0 :599_24_0 :599_25_0 :599_26_0"/>
    <junction id=":6_12_0" type="internal" x="1158.63" y="1410.83" incLanes=":6_5_0 -53_0" intLanes=":6_1_0 :6_2_0 :6_7_0 :6_8_0 :6_9_0 :6_10_0"/>
    <junction id=":6_13_0" type="internal" x="1154.95" y="1417.67" incLanes=":6_11_0 -49_0" intLanes=":6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_7_0 :6_8_0"/>
    <junction id=":611_6_0" type="internal" x="1203.21" y="514.87" incLanes=":611_1_0 612_0" intLanes=":611_3_0 :611_4_0 :611_5_0"/>
    <junction id=":617_12_0" type="internal" x="915.17" y="298.37" incLanes=":617_2_0 -705_0" intLanes=":617_4_0 :617_5_0 :617_6_0 :617_7_0 :617_10_0 :617_11_0"/>
    <junction id=":617_13_0" type="internal" x="912.84" y="291.72" incLanes=":617_8_0 -701_0" intLanes=":617_0_0 :617_1_0 :617_4_0 :617_5_0 :617_10_0 :617_11_0"/>
    <junction id=":644_12_0" type="internal" x="347.95" y="1839.80" incLanes=":644_2_0 -739_0" intLanes=":644_4_0 :644_5_0 :644_6_0 :644_7_0 :644_10_0 :644_11_0"/>
    <junction id=":644_13_0" type="internal" x="343.13" y="1831.99" incLanes=":644_8_0 -745_0" intLanes=":644_0_0 :644_1_0 :644_4_0 :644_5_0 :644_10_0 :644_11_0"/>
    <junction id=":651_12_0" type="internal" x="200.81" y="1650.89" incLanes=":651_5_0 -833_0" intLanes=":651_1_0 :651_2_0 :651_7_0 :651_8_0 :651_9_0 :651_10_0"/>
    <junction id=":651_13_0" type="internal" x="198.36" y="1659.99" incLanes=":651_11_0 652_0" intLanes=":651_1_0 :651_2_0 :651_3_0 :651_4_0 :651_7_0 :651_8_0"/>
    <junction id=":692_6_0" type="internal" x="1309.37" y="477.80" incLanes=":692_3_0 -841_0" intLanes=":692_0_0 :692_1_0 :692_5_0"/>
    <junction id=":704_6_0" type="internal" x="793.27" y="123.71" incLanes=":704_1_0 -849_0" intLanes=":704_3_0 :704_4_0 :704_5_0"/>
    <junction id=":72_20_0" type="internal" x="1020.08" y="1685.73" incLanes=":72_7_0 -118_0" intLanes=":72_2_0 :72_3_0 :72_9_0 :72_10_0 :72_11_0 :72_12_0 :72_13_0 :72_17_0 :72_18_0"/>
    <junction id=":72_21_0" type="internal" x="1012.04" y="1690.99" incLanes=":72_14_0 73_0" intLanes=":72_2_0 :72_3_0 :72_4_0 :72_5_0 :72_6_0 :72_9_0 :72_10_0 :72_11_0 :72_17_0 :72_18_0 :72_19_0"/>
    <junction id=":72_22_0" type="internal" x="1011.92" y="1691.09" incLanes=":72_15_0 73_0" intLanes=":72_0_0 :72_1_0 :72_5_0 :72_6_0 :72_10_0 :72_11_0 :72_17_0 :72_18_0 :72_19_0"/>
    <junction id=":728_6_0" type="internal" x="2142.03" y="1218.26" incLanes=":728_1_0 729_0" intLanes=":728_3_0 :728_4_0 :728_5_0"/>
    <junction id=":744_6_0" type="internal" x="421.76" y="1934.07" incLanes=":744_1_0 -1005_0" intLanes=":744_3_0 :744_4_0 :744_5_0"/>
    <junction id=":8_6_0" type="internal" x="1201.35" y="1233.38" incLanes=":8_1_0 49_0" intLanes=":8_3_0 :8_4_0 :8_5_0"/>
    <junction id=":84_6_0" type="internal" x="1207.80" y="1708.51" incLanes=":84_1_0 112_0" intLanes=":84_3_0 :84_4_0 :84_5_0"/>

    <connection from="-10" to="-3" fromLane="0" toLane="0" via=":2_6_0" dir="r" state="m"/>
    <connection from="-10" to="32" fromLane="0" toLane="0" via=":2_7_0" dir="s" state="m"/>
    <connection from="-10" to="12" fromLane="0" toLane="0" via=":2_8_0" dir="l" state="m"/>
    <connection from="-1005" to="-745" fromLane="0" toLane="0" via=":744_4_0" dir="r" state="M"/>
    <connection from="-1005" to="1007" fromLane="0" toLane="0" via=":744_5_0" dir="s" state="M"/>
    <connection from="-1007" to="1005" fromLane="0" toLane="0" via=":744_0_0" dir="s" state="M"/>
    <connection from="-1007" to="-745" fromLane="0" toLane="0" via=":744_1_0" dir="l" state="m"/>
    <connection from="-105" to="-55" fromLane="0" toLane="0" via=":54_0_0" dir="r" state="m"/>
    <connection from="-105" to="87" fromLane="0" toLane="0" via=":54_1_0" dir="s" state="m"/>
    <connection from="-105" to="89" fromLane="0" toLane="0" via=":54_2_0" dir="l" state="m"/>
    <connection from="-112" to="116" fromLane="0" toLane="0" via=":72_0_0" dir="r" state="m"/>
    <connection from="-112" to="118" fromLane="0" toLane="0" via=":72_1_0" dir="R" state="m"/>
    <connection from="-112" to="120" fromLane="0" toLane="0" via=":72_2_0" dir="s" state="m"/>
    <connection from="-112" to="-73" fromLane="0" toLane="0" via=":72_3_0" dir="l" state="m"/>
    <connection from="-116" to="118" fromLane="0" toLane="0" via=":72_16_0" dir="r" state="m"/>
    <connection from="-116" to="120" fromLane="0" toLane="0" via=":72_17_0" dir="R" state="m"/>
    <connection from="-116" to="-73" fromLane="0" toLane="0" via=":72_18_0" dir="s" state="m"/>
    <connection from="-116" to="112" fromLane="0" toLane="0" via=":72_19_0" dir="l" state="m"/>
    <connection from="-118" to="120" fromLane="0" toLane="0" via=":72_12_0" dir="r" state="M"/>
    <connection from="-118" to="-73" fromLane="0" toLane="0" via=":72_13_0" dir="s" state="M"/>
    <connection from="-118" to="112" fromLane="0" toLane="0" via=":72_14_0" dir="L" state="m"/>
    <connection from="-118" to="116" fromLane="0" toLane="0" via=":72_15_0" dir="l" state="m"/>
    <connection from="-12" to="10" fromLane="0" toLane="0" via=":2_9_0" dir="r" state="M"/>
    <connection from="-12" to="-3" fromLane="0" toLane="0" via=":2_10_0" dir="s" state="M"/>
    <connection from="-12" to="32" fromLane="0" toLane="0" via=":2_11_0" dir="l" state="m"/>
    <connection from="-120" to="-73" fromLane="0" toLane="0" via=":72_8_0" dir="r" state="m"/>
    <connection from="-120" to="112" fromLane="0" toLane="0" via=":72_9_0" dir="s" state="m"/>
    <connection from="-120" to="116" fromLane="0" toLane="0" via=":72_10_0" dir="L" state="m"/>
    <connection from="-120" to="118" fromLane="0" toLane="0" via=":72_11_0" dir="l" state="m"/>
    <connection from="-227" to="-32" fromLane="0" toLane="0" via=":31_0_0" dir="s" state="M"/>
    <connection from="-227" to="265" fromLane="0" toLane="0" via=":31_1_0" dir="l" state="m"/>
    <connection from="-234" to="-118" fromLane="0" toLane="0" via=":117_1_0" dir="r" state="M"/>
    <connection from="-249" to="-120" fromLane="0" toLane="0" via=":119_4_0" dir="r" state="m"/>
    <connection from="-249" to="-234" fromLane="0" toLane="0" via=":119_5_0" dir="R" state="m"/>
    <connection from="-249" to="257" fromLane="0" toLane="0" via=":119_6_0" dir="s" state="m"/>
    <connection from="-249" to="-227" fromLane="0" toLane="0" via=":119_7_0" dir="l" state="m"/>
    <connection from="-257" to="-227" fromLane="0" toLane="0" via=":119_12_0" dir="r" state="m"/>
    <connection from="-257" to="249" fromLane="0" toLane="0" via=":119_13_0" dir="R" state="m"/>
    <connection from="-257" to="-120" fromLane="0" toLane="0" via=":119_14_0" dir="s" state="m"/>
    <connection from="-257" to="-234" fromLane="0" toLane="0" via=":119_15_0" dir="l" state="m"/>
    <connection from="-261" to="-89" fromLane="0" toLane="0" via=":88_0_0" dir="s" state="M"/>
    <connection from="-265" to="227" fromLane="0" toLane="0" via=":31_2_0" dir="r" state="m"/>
    <connection from="-265" to="-32" fromLane="0" toLane="0" via=":31_3_0" dir="l" state="m"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_9_0" dir="r" state="M"/>
    <connection from="-3" to="9" fromLane="0" toLane="0" via=":1_10_0" dir="s" state="M"/>
    <connection from="-3" to="7" fromLane="0" toLane="0" via=":1_11_0" dir="L" state="m"/>
    <connection from="-32" to="12" fromLane="0" toLane="0" via=":2_0_0" dir="r" state="m"/>
    <connection from="-32" to="10" fromLane="0" toLane="0" via=":2_1_0" dir="s" state="m"/>
    <connection from="-32" to="-3" fromLane="0" toLane="0" via=":2_2_0" dir="l" state="m"/>
    <connection from="-34" to="40" fromLane="0" toLane="0" via=":4_8_0" dir="r" state="m"/>
    <connection from="-34" to="-5" fromLane="0" toLane="0" via=":4_9_0" dir="R" state="m"/>
    <connection from="-34" to="-10" fromLane="0" toLane="0" via=":4_10_0" dir="s" state="m"/>
    <connection from="-34" to="48" fromLane="0" toLane="0" via=":4_11_0" dir="l" state="m"/>
    <connection from="-378" to="390" fromLane="0" toLane="0" via=":260_0_0" dir="r" state="M"/>
    <connection from="-378" to="-261" fromLane="0" toLane="0" via=":260_1_0" dir="s" state="M"/>
    <connection from="-378" to="384" fromLane="0" toLane="0" via=":260_2_0" dir="l" state="m"/>
    <connection from="-384" to="378" fromLane="0" toLane="0" via=":260_3_0" dir="r" state="m"/>
    <connection from="-384" to="390" fromLane="0" toLane="0" via=":260_4_0" dir="s" state="m"/>
    <connection from="-384" to="-261" fromLane="0" toLane="0" via=":260_5_0" dir="l" state="m"/>
    <connection from="-390" to="-261" fromLane="0" toLane="0" via=":260_9_0" dir="r" state="m"/>
    <connection from="-390" to="384" fromLane="0" toLane="0" via=":260_10_0" dir="s" state="m"/>
    <connection from="-390" to="378" fromLane="0" toLane="0" via=":260_11_0" dir="l" state="m"/>
    <connection from="-392" to="443" fromLane="0" toLane="0" via=":104_0_0" dir="s" state="M"/>
    <connection from="-392" to="-105" fromLane="0" toLane="0" via=":104_1_0" dir="l" state="m"/>
    <connection from="-40" to="-5" fromLane="0" toLane="0" via=":4_4_0" dir="r" state="m"/>
    <connection from="-40" to="-10" fromLane="0" toLane="0" via=":4_5_0" dir="s" state="m"/>
    <connection from="-40" to="48" fromLane="0" toLane="0" via=":4_6_0" dir="L" state="m"/>
    <connection from="-40" to="34" fromLane="0" toLane="0" via=":4_7_0" dir="l" state="m"/>
    <connection from="-402" to="-257" fromLane="0" toLane="0" via=":256_3_0" dir="r" state="m"/>
    <connection from="-402" to="627" fromLane="0" toLane="0" via=":256_4_0" dir="s" state="m"/>
    <connection from="-402" to="459" fromLane="0" toLane="0" via=":256_5_0" dir="l" state="m"/>
    <connection from="-407" to="-378" fromLane="0" toLane="0" via=":377_0_0" dir="r" state="M"/>
    <connection from="-407" to="415" fromLane="0" toLane="0" via=":377_1_0" dir="s" state="M"/>
    <connection from="-407" to="413" fromLane="0" toLane="0" via=":377_2_0" dir="l" state="m"/>
    <connection from="-413" to="407" fromLane="0" toLane="0" via=":377_3_0" dir="r" state="m"/>
    <connection from="-413" to="-378" fromLane="0" toLane="0" via=":377_4_0" dir="s" state="m"/>
    <connection from="-413" to="415" fromLane="0" toLane="0" via=":377_5_0" dir="l" state="m"/>
    <connection from="-415" to="413" fromLane="0" toLane="0" via=":377_6_0" dir="r" state="M"/>
    <connection from="-415" to="407" fromLane="0" toLane="0" via=":377_7_0" dir="s" state="M"/>
    <connection from="-415" to="-378" fromLane="0" toLane="0" via=":377_8_0" dir="l" state="m"/>
    <connection from="-428" to="-71" fromLane="0" toLane="0" via=":70_0_0" dir="s" state="M"/>
    <connection from="-433" to="-112" fromLane="0" toLane="0" via=":84_0_0" dir="s" state="M"/>
    <connection from="-433" to="-85" fromLane="0" toLane="0" via=":84_1_0" dir="l" state="m"/>
    <connection from="-438" to="-579" fromLane="0" toLane="0" via=":414_4_0" dir="r" state="m"/>
    <connection from="-438" to="-415" fromLane="0" toLane="0" via=":414_5_0" dir="s" state="m"/>
    <connection from="-443" to="-105" fromLane="0" toLane="0" via=":104_4_0" dir="r" state="M"/>
    <connection from="-443" to="392" fromLane="0" toLane="0" via=":104_5_0" dir="s" state="M"/>
    <connection from="-448" to="838" fromLane="0" toLane="0" via=":11_6_0" dir="r" state="m"/>
    <connection from="-448" to="-12" fromLane="0" toLane="0" via=":11_7_0" dir="s" state="m"/>
    <connection from="-448" to="-402" fromLane="0" toLane="0" via=":11_8_0" dir="l" state="m"/>
    <connection from="-452" to="-62" fromLane="0" toLane="0" via=":61_1_0" dir="r" state="M"/>
    <connection from="-459" to="402" fromLane="0" toLane="0" via=":256_6_0" dir="r" state="M"/>
    <connection from="-459" to="-257" fromLane="0" toLane="0" via=":256_7_0" dir="s" state="M"/>
    <connection from="-459" to="627" fromLane="0" toLane="0" via=":256_8_0" dir="l" state="m"/>
    <connection from="-465" to="469" fromLane="0" toLane="0" via=":437_12_0" dir="r" state="m"/>
    <connection from="-465" to="481" fromLane="0" toLane="0" via=":437_13_0" dir="R" state="m"/>
    <connection from="-465" to="-438" fromLane="0" toLane="0" via=":437_14_0" dir="s" state="m"/>
    <connection from="-465" to="549" fromLane="0" toLane="0" via=":437_15_0" dir="l" state="m"/>
    <connection from="-469" to="481" fromLane="0" toLane="0" via=":437_8_0" dir="r" state="m"/>
    <connection from="-469" to="-438" fromLane="0" toLane="0" via=":437_9_0" dir="R" state="m"/>
    <connection from="-469" to="549" fromLane="0" toLane="0" via=":437_10_0" dir="L" state="m"/>
    <connection from="-469" to="465" fromLane="0" toLane="0" via=":437_11_0" dir="l" state="m"/>
    <connection from="-48" to="34" fromLane="0" toLane="0" via=":4_12_0" dir="r" state="M"/>
    <connection from="-48" to="40" fromLane="0" toLane="0" via=":4_13_0" dir="R" state="M"/>
    <connection from="-48" to="-5" fromLane="0" toLane="0" via=":4_14_0" dir="s" state="M"/>
    <connection from="-48" to="-10" fromLane="0" toLane="0" via=":4_15_0" dir="l" state="m"/>
    <connection from="-481" to="-438" fromLane="0" toLane="0" via=":437_4_0" dir="r" state="M"/>
    <connection from="-481" to="549" fromLane="0" toLane="0" via=":437_5_0" dir="s" state="M"/>
    <connection from="-481" to="465" fromLane="0" toLane="0" via=":437_6_0" dir="L" state="m"/>
    <connection from="-481" to="469" fromLane="0" toLane="0" via=":437_7_0" dir="l" state="m"/>
    <connection from="-49" to="55" fromLane="0" toLane="0" via=":6_3_0" dir="r" state="M"/>
    <connection from="-49" to="53" fromLane="0" toLane="0" via=":6_4_0" dir="s" state="M"/>
    <connection from="-49" to="-7" fromLane="0" toLane="0" via=":6_5_0" dir="l" state="m"/>
    <connection from="-5" to="9" fromLane="0" toLane="0" via=":1_6_0" dir="r" state="m"/>
    <connection from="-5" to="7" fromLane="0" toLane="0" via=":1_7_0" dir="s" state="m"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_8_0" dir="l" state="m"/>
    <connection from="-53" to="-7" fromLane="0" toLane="0" via=":6_9_0" dir="r" state="M"/>
    <connection from="-53" to="49" fromLane="0" toLane="0" via=":6_10_0" dir="s" state="M"/>
    <connection from="-53" to="55" fromLane="0" toLane="0" via=":6_11_0" dir="l" state="m"/>
    <connection from="-549" to="465" fromLane="0" toLane="0" via=":437_16_0" dir="r" state="M"/>
    <connection from="-549" to="469" fromLane="0" toLane="0" via=":437_17_0" dir="R" state="M"/>
    <connection from="-549" to="481" fromLane="0" toLane="0" via=":437_18_0" dir="s" state="M"/>
    <connection from="-549" to="-438" fromLane="0" toLane="0" via=":437_19_0" dir="l" state="m"/>
    <connection from="-55" to="53" fromLane="0" toLane="0" via=":6_0_0" dir="r" state="m"/>
    <connection from="-55" to="-7" fromLane="0" toLane="0" via=":6_1_0" dir="L" state="m"/>
    <connection from="-55" to="49" fromLane="0" toLane="0" via=":6_2_0" dir="l" state="m"/>
    <connection from="-556" to="-448" fromLane="0" toLane="0" via=":447_4_0" dir="s" state="M"/>
    <connection from="-556" to="-459" fromLane="0" toLane="0" via=":447_5_0" dir="L" state="m"/>
    <connection from="-56" to="-49" fromLane="0" toLane="0" via=":8_0_0" dir="L" state="M"/>
    <connection from="-56" to="-9" fromLane="0" toLane="0" via=":8_1_0" dir="l" state="m"/>
    <connection from="-560" to="-452" fromLane="0" toLane="0" via=":451_0_0" dir="r" state="m"/>
    <connection from="-560" to="564" fromLane="0" toLane="0" via=":451_1_0" dir="l" state="m"/>
    <connection from="-564" to="560" fromLane="0" toLane="0" via=":451_2_0" dir="r" state="M"/>
    <connection from="-564" to="-452" fromLane="0" toLane="0" via=":451_3_0" dir="s" state="M"/>
    <connection from="-566" to="-66" fromLane="0" toLane="0" via=":65_0_0" dir="l" state="M"/>
    <connection from="-576" to="-465" fromLane="0" toLane="0" via=":464_4_0" dir="r" state="M"/>
    <connection from="-576" to="577" fromLane="0" toLane="0" via=":464_5_0" dir="R" state="M"/>
    <connection from="-577" to="576" fromLane="0" toLane="0" via=":464_0_0" dir="L" state="M"/>
    <connection from="-577" to="-465" fromLane="0" toLane="0" via=":464_1_0" dir="l" state="m"/>
    <connection from="-579" to="-481" fromLane="0" toLane="0" via=":480_4_0" dir="r" state="m"/>
    <connection from="-579" to="732" fromLane="0" toLane="0" via=":480_5_0" dir="l" state="m"/>
    <connection from="-59" to="-34" fromLane="0" toLane="0" via=":33_0_0" dir="r" state="M"/>
    <connection from="-59" to="60" fromLane="0" toLane="0" via=":33_1_0" dir="R" state="M"/>
    <connection from="-59" to="62" fromLane="0" toLane="0" via=":33_2_0" dir="s" state="M"/>
    <connection from="-59" to="66" fromLane="0" toLane="0" via=":33_3_0" dir="l" state="m"/>
    <connection from="-590" to="600" fromLane="0" toLane="0" via=":555_0_0" dir="r" state="M"/>
    <connection from="-590" to="604" fromLane="0" toLane="0" via=":555_1_0" dir="s" state="M"/>
    <connection from="-590" to="-556" fromLane="0" toLane="0" via=":555_2_0" dir="l" state="m"/>
    <connection from="-60" to="62" fromLane="0" toLane="0" via=":33_12_0" dir="r" state="m"/>
    <connection from="-60" to="66" fromLane="0" toLane="0" via=":33_13_0" dir="s" state="m"/>
    <connection from="-60" to="59" fromLane="0" toLane="0" via=":33_14_0" dir="L" state="m"/>
    <connection from="-60" to="-34" fromLane="0" toLane="0" via=":33_15_0" dir="l" state="m"/>
    <connection from="-600" to="604" fromLane="0" toLane="0" via=":555_9_0" dir="r" state="m"/>
    <connection from="-600" to="-556" fromLane="0" toLane="0" via=":555_10_0" dir="s" state="m"/>
    <connection from="-600" to="590" fromLane="0" toLane="0" via=":555_11_0" dir="l" state="m"/>
    <connection from="-604" to="-556" fromLane="0" toLane="0" via=":555_6_0" dir="r" state="M"/>
    <connection from="-604" to="590" fromLane="0" toLane="0" via=":555_7_0" dir="s" state="M"/>
    <connection from="-604" to="600" fromLane="0" toLane="0" via=":555_8_0" dir="l" state="m"/>
    <connection from="-612" to="-566" fromLane="0" toLane="0" via=":559_2_0" dir="r" state="M"/>
    <connection from="-612" to="-560" fromLane="0" toLane="0" via=":559_3_0" dir="l" state="m"/>
    <connection from="-614" to="618" fromLane="0" toLane="0" via=":563_6_0" dir="r" state="m"/>
    <connection from="-614" to="-564" fromLane="0" toLane="0" via=":563_7_0" dir="s" state="m"/>
    <connection from="-614" to="620" fromLane="0" toLane="0" via=":563_8_0" dir="l" state="m"/>
    <connection from="-618" to="-564" fromLane="0" toLane="0" via=":563_3_0" dir="r" state="M"/>
    <connection from="-618" to="620" fromLane="0" toLane="0" via=":563_4_0" dir="s" state="M"/>
    <connection from="-618" to="614" fromLane="0" toLane="0" via=":563_5_0" dir="l" state="m"/>
    <connection from="-62" to="66" fromLane="0" toLane="0" via=":33_8_0" dir="r" state="M"/>
    <connection from="-62" to="59" fromLane="0" toLane="0" via=":33_9_0" dir="s" state="M"/>
    <connection from="-62" to="-34" fromLane="0" toLane="0" via=":33_10_0" dir="L" state="m"/>
    <connection from="-62" to="60" fromLane="0" toLane="0" via=":33_11_0" dir="l" state="m"/>
    <connection from="-620" to="614" fromLane="0" toLane="0" via=":563_9_0" dir="r" state="M"/>
    <connection from="-620" to="618" fromLane="0" toLane="0" via=":563_10_0" dir="s" state="M"/>
    <connection from="-620" to="-564" fromLane="0" toLane="0" via=":563_11_0" dir="l" state="m"/>
    <connection from="-627" to="459" fromLane="0" toLane="0" via=":256_9_0" dir="r" state="m"/>
    <connection from="-627" to="402" fromLane="0" toLane="0" via=":256_10_0" dir="R" state="m"/>
    <connection from="-627" to="-257" fromLane="0" toLane="0" via=":256_11_0" dir="s" state="m"/>
    <connection from="-645" to="-590" fromLane="0" toLane="0" via=":589_4_0" dir="r" state="M"/>
    <connection from="-645" to="-627" fromLane="0" toLane="0" via=":589_5_0" dir="s" state="M"/>
    <connection from="-646" to="-600" fromLane="0" toLane="0" via=":599_10_0" dir="r" state="m"/>
    <connection from="-646" to="652" fromLane="0" toLane="0" via=":599_11_0" dir="R" state="m"/>
    <connection from="-646" to="688" fromLane="0" toLane="0" via=":599_12_0" dir="s" state="m"/>
    <connection from="-646" to="650" fromLane="0" toLane="0" via=":599_13_0" dir="L" state="m"/>
    <connection from="-646" to="656" fromLane="0" toLane="0" via=":599_14_0" dir="l" state="m"/>
    <connection from="-650" to="656" fromLane="0" toLane="0" via=":599_20_0" dir="r" state="m"/>
    <connection from="-650" to="646" fromLane="0" toLane="0" via=":599_21_0" dir="R" state="m"/>
    <connection from="-650" to="-600" fromLane="0" toLane="0" via=":599_22_0" dir="s" state="m"/>
    <connection from="-650" to="652" fromLane="0" toLane="0" via=":599_23_0" dir="L" state="m"/>
    <connection from="-650" to="688" fromLane="0" toLane="0" via=":599_24_0" dir="l" state="m"/>
    <connection from="-652" to="688" fromLane="0" toLane="0" via=":599_0_0" dir="r" state="M"/>
    <connection from="-652" to="650" fromLane="0" toLane="0" via=":599_1_0" dir="R" state="M"/>
    <connection from="-652" to="656" fromLane="0" toLane="0" via=":599_2_0" dir="s" state="M"/>
    <connection from="-652" to="646" fromLane="0" toLane="0" via=":599_3_0" dir="L" state="m"/>
    <connection from="-652" to="-600" fromLane="0" toLane="0" via=":599_4_0" dir="l" state="m"/>
    <connection from="-656" to="646" fromLane="0" toLane="0" via=":599_15_0" dir="r" state="M"/>
    <connection from="-656" to="-600" fromLane="0" toLane="0" via=":599_16_0" dir="R" state="M"/>
    <connection from="-656" to="652" fromLane="0" toLane="0" via=":599_17_0" dir="s" state="M"/>
    <connection from="-656" to="688" fromLane="0" toLane="0" via=":599_18_0" dir="L" state="m"/>
    <connection from="-656" to="650" fromLane="0" toLane="0" via=":599_19_0" dir="l" state="m"/>
    <connection from="-66" to="59" fromLane="0" toLane="0" via=":33_4_0" dir="r" state="m"/>
    <connection from="-66" to="-34" fromLane="0" toLane="0" via=":33_5_0" dir="R" state="m"/>
    <connection from="-66" to="60" fromLane="0" toLane="0" via=":33_6_0" dir="s" state="m"/>
    <connection from="-66" to="62" fromLane="0" toLane="0" via=":33_7_0" dir="l" state="m"/>
    <connection from="-688" to="650" fromLane="0" toLane="0" via=":599_25_0" dir="r" state="m"/>
    <connection from="-688" to="656" fromLane="0" toLane="0" via=":599_26_0" dir="R" state="m"/>
    <connection from="-688" to="646" fromLane="0" toLane="0" via=":599_27_0" dir="s" state="m"/>
    <connection from="-688" to="-600" fromLane="0" toLane="0" via=":599_28_0" dir="L" state="m"/>
    <connection from="-688" to="652" fromLane="0" toLane="0" via=":599_29_0" dir="l" state="m"/>
    <connection from="-693" to="-612" fromLane="0" toLane="0" via=":611_0_0" dir="s" state="M"/>
    <connection from="-693" to="699" fromLane="0" toLane="0" via=":611_1_0" dir="l" state="m"/>
    <connection from="-699" to="693" fromLane="0" toLane="0" via=":611_2_0" dir="r" state="m"/>
    <connection from="-699" to="-612" fromLane="0" toLane="0" via=":611_3_0" dir="l" state="m"/>
    <connection from="-7" to="3" fromLane="0" toLane="0" via=":1_0_0" dir="R" state="m"/>
    <connection from="-7" to="5" fromLane="0" toLane="0" via=":1_1_0" dir="s" state="m"/>
    <connection from="-7" to="9" fromLane="0" toLane="0" via=":1_2_0" dir="l" state="m"/>
    <connection from="-701" to="-618" fromLane="0" toLane="0" via=":617_0_0" dir="r" state="M"/>
    <connection from="-701" to="705" fromLane="0" toLane="0" via=":617_1_0" dir="s" state="M"/>
    <connection from="-701" to="715" fromLane="0" toLane="0" via=":617_2_0" dir="l" state="m"/>
    <connection from="-705" to="715" fromLane="0" toLane="0" via=":617_6_0" dir="r" state="M"/>
    <connection from="-705" to="701" fromLane="0" toLane="0" via=":617_7_0" dir="s" state="M"/>
    <connection from="-705" to="-618" fromLane="0" toLane="0" via=":617_8_0" dir="l" state="m"/>
    <connection from="-71" to="85" fromLane="0" toLane="0" via=":52_3_0" dir="r" state="m"/>
    <connection from="-71" to="73" fromLane="0" toLane="0" via=":52_4_0" dir="R" state="m"/>
    <connection from="-71" to="-53" fromLane="0" toLane="0" via=":52_5_0" dir="l" state="m"/>
    <connection from="-715" to="701" fromLane="0" toLane="0" via=":617_3_0" dir="r" state="m"/>
    <connection from="-715" to="-618" fromLane="0" toLane="0" via=":617_4_0" dir="s" state="m"/>
    <connection from="-715" to="705" fromLane="0" toLane="0" via=":617_5_0" dir="l" state="m"/>
    <connection from="-729" to="-413" fromLane="0" toLane="0" via=":412_0_0" dir="l" state="M"/>
    <connection from="-73" to="-53" fromLane="0" toLane="0" via=":52_9_0" dir="s" state="M"/>
    <connection from="-73" to="71" fromLane="0" toLane="0" via=":52_10_0" dir="L" state="m"/>
    <connection from="-73" to="85" fromLane="0" toLane="0" via=":52_11_0" dir="l" state="m"/>
    <connection from="-732" to="579" fromLane="0" toLane="0" via=":480_0_0" dir="r" state="M"/>
    <connection from="-732" to="-481" fromLane="0" toLane="0" via=":480_1_0" dir="s" state="M"/>
    <connection from="-739" to="-645" fromLane="0" toLane="0" via=":644_6_0" dir="r" state="M"/>
    <connection from="-739" to="745" fromLane="0" toLane="0" via=":644_7_0" dir="s" state="M"/>
    <connection from="-739" to="751" fromLane="0" toLane="0" via=":644_8_0" dir="l" state="m"/>
    <connection from="-745" to="751" fromLane="0" toLane="0" via=":644_0_0" dir="r" state="M"/>
    <connection from="-745" to="739" fromLane="0" toLane="0" via=":644_1_0" dir="s" state="M"/>
    <connection from="-745" to="-645" fromLane="0" toLane="0" via=":644_2_0" dir="l" state="m"/>
    <connection from="-751" to="739" fromLane="0" toLane="0" via=":644_9_0" dir="r" state="m"/>
    <connection from="-751" to="-645" fromLane="0" toLane="0" via=":644_10_0" dir="s" state="m"/>
    <connection from="-751" to="745" fromLane="0" toLane="0" via=":644_11_0" dir="l" state="m"/>
    <connection from="-753" to="-650" fromLane="0" toLane="0" via=":649_1_0" dir="l" state="M"/>
    <connection from="-755" to="-652" fromLane="0" toLane="0" via=":651_6_0" dir="r" state="m"/>
    <connection from="-755" to="-739" fromLane="0" toLane="0" via=":651_7_0" dir="L" state="m"/>
    <connection from="-755" to="833" fromLane="0" toLane="0" via=":651_8_0" dir="l" state="m"/>
    <connection from="-833" to="755" fromLane="0" toLane="0" via=":651_9_0" dir="r" state="M"/>
    <connection from="-833" to="-652" fromLane="0" toLane="0" via=":651_10_0" dir="s" state="M"/>
    <connection from="-833" to="-739" fromLane="0" toLane="0" via=":651_11_0" dir="l" state="m"/>
    <connection from="-838" to="-12" fromLane="0" toLane="0" via=":11_3_0" dir="r" state="M"/>
    <connection from="-838" to="-402" fromLane="0" toLane="0" via=":11_4_0" dir="s" state="M"/>
    <connection from="-838" to="448" fromLane="0" toLane="0" via=":11_5_0" dir="l" state="m"/>
    <connection from="-841" to="843" fromLane="0" toLane="0" via=":692_0_0" dir="r" state="M"/>
    <connection from="-841" to="-693" fromLane="0" toLane="0" via=":692_1_0" dir="s" state="M"/>
    <connection from="-843" to="-693" fromLane="0" toLane="0" via=":692_4_0" dir="r" state="m"/>
    <connection from="-843" to="841" fromLane="0" toLane="0" via=":692_5_0" dir="l" state="m"/>
    <connection from="-847" to="-705" fromLane="0" toLane="0" via=":704_2_0" dir="r" state="m"/>
    <connection from="-847" to="849" fromLane="0" toLane="0" via=":704_3_0" dir="l" state="m"/>
    <connection from="-849" to="847" fromLane="0" toLane="0" via=":704_4_0" dir="r" state="M"/>
    <connection from="-849" to="-705" fromLane="0" toLane="0" via=":704_5_0" dir="s" state="M"/>
    <connection from="-85" to="73" fromLane="0" toLane="0" via=":52_0_0" dir="r" state="m"/>
    <connection from="-85" to="-53" fromLane="0" toLane="0" via=":52_1_0" dir="L" state="m"/>
    <connection from="-85" to="71" fromLane="0" toLane="0" via=":52_2_0" dir="l" state="m"/>
    <connection from="-853" to="-715" fromLane="0" toLane="0" via=":714_0_0" dir="r" state="M"/>
    <connection from="-858" to="-60" fromLane="0" toLane="0" via=":47_4_0" dir="s" state="M"/>
    <connection from="-858" to="-48" fromLane="0" toLane="0" via=":47_5_0" dir="l" state="m"/>
    <connection from="-87" to="89" fromLane="0" toLane="0" via=":54_6_0" dir="r" state="m"/>
    <connection from="-87" to="105" fromLane="0" toLane="0" via=":54_7_0" dir="s" state="m"/>
    <connection from="-87" to="-55" fromLane="0" toLane="0" via=":54_8_0" dir="l" state="m"/>
    <connection from="-89" to="105" fromLane="0" toLane="0" via=":54_3_0" dir="r" state="M"/>
    <connection from="-89" to="-55" fromLane="0" toLane="0" via=":54_4_0" dir="s" state="M"/>
    <connection from="-89" to="87" fromLane="0" toLane="0" via=":54_5_0" dir="l" state="m"/>
    <connection from="-9" to="7" fromLane="0" toLane="0" via=":1_3_0" dir="r" state="M"/>
    <connection from="-9" to="3" fromLane="0" toLane="0" via=":1_4_0" dir="s" state="M"/>
    <connection from="-9" to="5" fromLane="0" toLane="0" via=":1_5_0" dir="l" state="m"/>
    <connection from="-966" to="-407" fromLane="0" toLane="0" via=":406_0_0" dir="l" state="M"/>
    <connection from="-969" to="-729" fromLane="0" toLane="0" via=":728_0_0" dir="s" state="M"/>
    <connection from="-969" to="-732" fromLane="0" toLane="0" via=":728_1_0" dir="l" state="m"/>
    <connection from="-972" to="998" fromLane="0" toLane="0" via=":468_3_0" dir="r" state="M"/>
    <connection from="-972" to="-469" fromLane="0" toLane="0" via=":468_4_0" dir="R" state="M"/>
    <connection from="-972" to="-576" fromLane="0" toLane="0" via=":468_5_0" dir="s" state="M"/>
    <connection from="-998" to="-469" fromLane="0" toLane="0" via=":468_0_0" dir="r" state="m"/>
    <connection from="-998" to="-576" fromLane="0" toLane="0" via=":468_1_0" dir="s" state="m"/>
    <connection from="-998" to="972" fromLane="0" toLane="0" via=":468_2_0" dir="l" state="m"/>
    <connection from="10" to="48" fromLane="0" toLane="0" via=":4_16_0" dir="r" state="m"/>
    <connection from="10" to="34" fromLane="0" toLane="0" via=":4_17_0" dir="s" state="m"/>
    <connection from="10" to="40" fromLane="0" toLane="0" via=":4_18_0" dir="L" state="m"/>
    <connection from="10" to="-5" fromLane="0" toLane="0" via=":4_19_0" dir="l" state="m"/>
    <connection from="1005" to="-751" fromLane="0" toLane="0" via=":750_0_0" dir="l" state="M"/>
    <connection from="105" to="392" fromLane="0" toLane="0" via=":104_2_0" dir="r" state="m"/>
    <connection from="105" to="443" fromLane="0" toLane="0" via=":104_3_0" dir="l" state="m"/>
    <connection from="112" to="-85" fromLane="0" toLane="0" via=":84_4_0" dir="r" state="M"/>
    <connection from="112" to="433" fromLane="0" toLane="0" via=":84_5_0" dir="s" state="M"/>
    <connection from="118" to="234" fromLane="0" toLane="0" via=":117_0_0" dir="l" state="M"/>
    <connection from="12" to="-402" fromLane="0" toLane="0" via=":11_0_0" dir="r" state="m"/>
    <connection from="12" to="448" fromLane="0" toLane="0" via=":11_1_0" dir="s" state="m"/>
    <connection from="12" to="838" fromLane="0" toLane="0" via=":11_2_0" dir="l" state="m"/>
    <connection from="120" to="-234" fromLane="0" toLane="0" via=":119_0_0" dir="r" state="m"/>
    <connection from="120" to="257" fromLane="0" toLane="0" via=":119_1_0" dir="s" state="m"/>
    <connection from="120" to="-227" fromLane="0" toLane="0" via=":119_2_0" dir="L" state="m"/>
    <connection from="120" to="249" fromLane="0" toLane="0" via=":119_3_0" dir="l" state="m"/>
    <connection from="227" to="249" fromLane="0" toLane="0" via=":119_8_0" dir="r" state="M"/>
    <connection from="227" to="-120" fromLane="0" toLane="0" via=":119_9_0" dir="R" state="M"/>
    <connection from="227" to="-234" fromLane="0" toLane="0" via=":119_10_0" dir="s" state="M"/>
    <connection from="227" to="257" fromLane="0" toLane="0" via=":119_11_0" dir="l" state="m"/>
    <connection from="234" to="257" fromLane="0" toLane="0" via=":119_16_0" dir="r" state="M"/>
    <connection from="234" to="-227" fromLane="0" toLane="0" via=":119_17_0" dir="s" state="M"/>
    <connection from="234" to="249" fromLane="0" toLane="0" via=":119_18_0" dir="L" state="m"/>
    <connection from="234" to="-120" fromLane="0" toLane="0" via=":119_19_0" dir="l" state="m"/>
    <connection from="249" to="-265" fromLane="0" toLane="0" via=":248_1_0" dir="r" state="M"/>
    <connection from="257" to="627" fromLane="0" toLane="0" via=":256_0_0" dir="R" state="M"/>
    <connection from="257" to="459" fromLane="0" toLane="0" via=":256_1_0" dir="s" state="M"/>
    <connection from="257" to="402" fromLane="0" toLane="0" via=":256_2_0" dir="l" state="m"/>
    <connection from="261" to="384" fromLane="0" toLane="0" via=":260_6_0" dir="r" state="M"/>
    <connection from="261" to="378" fromLane="0" toLane="0" via=":260_7_0" dir="s" state="M"/>
    <connection from="261" to="390" fromLane="0" toLane="0" via=":260_8_0" dir="l" state="m"/>
    <connection from="265" to="-249" fromLane="0" toLane="0" via=":248_0_0" dir="l" state="M"/>
    <connection from="3" to="32" fromLane="0" toLane="0" via=":2_3_0" dir="r" state="M"/>
    <connection from="3" to="12" fromLane="0" toLane="0" via=":2_4_0" dir="s" state="M"/>
    <connection from="3" to="10" fromLane="0" toLane="0" via=":2_5_0" dir="l" state="m"/>
    <connection from="32" to="265" fromLane="0" toLane="0" via=":31_4_0" dir="r" state="M"/>
    <connection from="32" to="227" fromLane="0" toLane="0" via=":31_5_0" dir="s" state="M"/>
    <connection from="34" to="60" fromLane="0" toLane="0" via=":33_16_0" dir="r" state="m"/>
    <connection from="34" to="62" fromLane="0" toLane="0" via=":33_17_0" dir="R" state="m"/>
    <connection from="34" to="66" fromLane="0" toLane="0" via=":33_18_0" dir="s" state="m"/>
    <connection from="34" to="59" fromLane="0" toLane="0" via=":33_19_0" dir="l" state="m"/>
    <connection from="378" to="415" fromLane="0" toLane="0" via=":377_9_0" dir="r" state="m"/>
    <connection from="378" to="413" fromLane="0" toLane="0" via=":377_10_0" dir="s" state="m"/>
    <connection from="378" to="407" fromLane="0" toLane="0" via=":377_11_0" dir="l" state="m"/>
    <connection from="390" to="-392" fromLane="0" toLane="0" via=":389_0_0" dir="s" state="M"/>
    <connection from="392" to="-390" fromLane="0" toLane="0" via=":389_1_0" dir="s" state="M"/>
    <connection from="40" to="-59" fromLane="0" toLane="0" via=":39_4_0" dir="r" state="m"/>
    <connection from="40" to="-56" fromLane="0" toLane="0" via=":39_5_0" dir="l" state="m"/>
    <connection from="402" to="448" fromLane="0" toLane="0" via=":11_9_0" dir="r" state="M"/>
    <connection from="402" to="838" fromLane="0" toLane="0" via=":11_10_0" dir="s" state="M"/>
    <connection from="402" to="-12" fromLane="0" toLane="0" via=":11_11_0" dir="l" state="m"/>
    <connection from="407" to="966" fromLane="0" toLane="0" via=":406_1_0" dir="r" state="M"/>
    <connection from="413" to="729" fromLane="0" toLane="0" via=":412_1_0" dir="r" state="M"/>
    <connection from="415" to="438" fromLane="0" toLane="0" via=":414_0_0" dir="R" state="M"/>
    <connection from="415" to="-579" fromLane="0" toLane="0" via=":414_1_0" dir="s" state="M"/>
    <connection from="428" to="-443" fromLane="0" toLane="0" via=":427_2_0" dir="r" state="m"/>
    <connection from="428" to="-433" fromLane="0" toLane="0" via=":427_3_0" dir="l" state="m"/>
    <connection from="433" to="-428" fromLane="0" toLane="0" via=":427_4_0" dir="r" state="M"/>
    <connection from="433" to="-443" fromLane="0" toLane="0" via=":427_5_0" dir="s" state="M"/>
    <connection from="438" to="549" fromLane="0" toLane="0" via=":437_0_0" dir="r" state="m"/>
    <connection from="438" to="465" fromLane="0" toLane="0" via=":437_1_0" dir="s" state="m"/>
    <connection from="438" to="469" fromLane="0" toLane="0" via=":437_2_0" dir="L" state="m"/>
    <connection from="438" to="481" fromLane="0" toLane="0" via=":437_3_0" dir="l" state="m"/>
    <connection from="443" to="-433" fromLane="0" toLane="0" via=":427_0_0" dir="s" state="M"/>
    <connection from="443" to="-428" fromLane="0" toLane="0" via=":427_1_0" dir="l" state="m"/>
    <connection from="448" to="-459" fromLane="0" toLane="0" via=":447_2_0" dir="r" state="M"/>
    <connection from="448" to="556" fromLane="0" toLane="0" via=":447_3_0" dir="s" state="M"/>
    <connection from="452" to="564" fromLane="0" toLane="0" via=":451_4_0" dir="s" state="M"/>
    <connection from="452" to="560" fromLane="0" toLane="0" via=":451_5_0" dir="l" state="m"/>
    <connection from="459" to="556" fromLane="0" toLane="0" via=":447_0_0" dir="s" state="m"/>
    <connection from="459" to="-448" fromLane="0" toLane="0" via=":447_1_0" dir="l" state="m"/>
    <connection from="465" to="577" fromLane="0" toLane="0" via=":464_2_0" dir="r" state="m"/>
    <connection from="465" to="576" fromLane="0" toLane="0" via=":464_3_0" dir="l" state="m"/>
    <connection from="469" to="-576" fromLane="0" toLane="0" via=":468_9_0" dir="r" state="m"/>
    <connection from="469" to="972" fromLane="0" toLane="0" via=":468_10_0" dir="s" state="m"/>
    <connection from="469" to="998" fromLane="0" toLane="0" via=":468_11_0" dir="l" state="m"/>
    <connection from="48" to="858" fromLane="0" toLane="0" via=":47_0_0" dir="r" state="m"/>
    <connection from="48" to="-60" fromLane="0" toLane="0" via=":47_1_0" dir="l" state="m"/>
    <connection from="481" to="732" fromLane="0" toLane="0" via=":480_2_0" dir="s" state="M"/>
    <connection from="481" to="579" fromLane="0" toLane="0" via=":480_3_0" dir="l" state="m"/>
    <connection from="49" to="-9" fromLane="0" toLane="0" via=":8_4_0" dir="r" state="M"/>
    <connection from="49" to="56" fromLane="0" toLane="0" via=":8_5_0" dir="R" state="M"/>
    <connection from="5" to="-10" fromLane="0" toLane="0" via=":4_0_0" dir="r" state="M"/>
    <connection from="5" to="48" fromLane="0" toLane="0" via=":4_1_0" dir="s" state="M"/>
    <connection from="5" to="34" fromLane="0" toLane="0" via=":4_2_0" dir="L" state="m"/>
    <connection from="5" to="40" fromLane="0" toLane="0" via=":4_3_0" dir="l" state="m"/>
    <connection from="53" to="71" fromLane="0" toLane="0" via=":52_6_0" dir="r" state="M"/>
    <connection from="53" to="85" fromLane="0" toLane="0" via=":52_7_0" dir="R" state="M"/>
    <connection from="53" to="73" fromLane="0" toLane="0" via=":52_8_0" dir="s" state="M"/>
    <connection from="549" to="-577" fromLane="0" toLane="0" via=":548_0_0" dir="l" state="M"/>
    <connection from="55" to="87" fromLane="0" toLane="0" via=":54_9_0" dir="r" state="M"/>
    <connection from="55" to="89" fromLane="0" toLane="0" via=":54_10_0" dir="s" state="M"/>
    <connection from="55" to="105" fromLane="0" toLane="0" via=":54_11_0" dir="l" state="m"/>
    <connection from="556" to="590" fromLane="0" toLane="0" via=":555_3_0" dir="r" state="m"/>
    <connection from="556" to="600" fromLane="0" toLane="0" via=":555_4_0" dir="s" state="m"/>
    <connection from="556" to="604" fromLane="0" toLane="0" via=":555_5_0" dir="l" state="m"/>
    <connection from="56" to="-40" fromLane="0" toLane="0" via=":39_0_0" dir="r" state="M"/>
    <connection from="56" to="-59" fromLane="0" toLane="0" via=":39_1_0" dir="s" state="M"/>
    <connection from="560" to="612" fromLane="0" toLane="0" via=":559_4_0" dir="r" state="m"/>
    <connection from="560" to="-566" fromLane="0" toLane="0" via=":559_5_0" dir="l" state="m"/>
    <connection from="564" to="620" fromLane="0" toLane="0" via=":563_0_0" dir="r" state="m"/>
    <connection from="564" to="614" fromLane="0" toLane="0" via=":563_1_0" dir="s" state="m"/>
    <connection from="564" to="618" fromLane="0" toLane="0" via=":563_2_0" dir="l" state="m"/>
    <connection from="566" to="-560" fromLane="0" toLane="0" via=":559_0_0" dir="r" state="M"/>
    <connection from="566" to="612" fromLane="0" toLane="0" via=":559_1_0" dir="l" state="M"/>
    <connection from="576" to="972" fromLane="0" toLane="0" via=":468_6_0" dir="s" state="M"/>
    <connection from="576" to="998" fromLane="0" toLane="0" via=":468_7_0" dir="L" state="m"/>
    <connection from="576" to="-469" fromLane="0" toLane="0" via=":468_8_0" dir="l" state="m"/>
    <connection from="577" to="-549" fromLane="0" toLane="0" via=":548_1_0" dir="r" state="M"/>
    <connection from="579" to="-415" fromLane="0" toLane="0" via=":414_2_0" dir="s" state="M"/>
    <connection from="579" to="438" fromLane="0" toLane="0" via=":414_3_0" dir="l" state="m"/>
    <connection from="59" to="-56" fromLane="0" toLane="0" via=":39_2_0" dir="s" state="M"/>
    <connection from="59" to="-40" fromLane="0" toLane="0" via=":39_3_0" dir="l" state="m"/>
    <connection from="590" to="-627" fromLane="0" toLane="0" via=":589_2_0" dir="r" state="m"/>
    <connection from="590" to="645" fromLane="0" toLane="0" via=":589_3_0" dir="l" state="m"/>
    <connection from="60" to="-48" fromLane="0" toLane="0" via=":47_2_0" dir="r" state="M"/>
    <connection from="60" to="858" fromLane="0" toLane="0" via=":47_3_0" dir="s" state="M"/>
    <connection from="600" to="652" fromLane="0" toLane="0" via=":599_5_0" dir="r" state="m"/>
    <connection from="600" to="688" fromLane="0" toLane="0" via=":599_6_0" dir="R" state="m"/>
    <connection from="600" to="650" fromLane="0" toLane="0" via=":599_7_0" dir="s" state="m"/>
    <connection from="600" to="656" fromLane="0" toLane="0" via=":599_8_0" dir="L" state="m"/>
    <connection from="600" to="646" fromLane="0" toLane="0" via=":599_9_0" dir="l" state="m"/>
    <connection from="604" to="-646" fromLane="0" toLane="0" via=":603_0_0" dir="r" state="M"/>
    <connection from="612" to="699" fromLane="0" toLane="0" via=":611_4_0" dir="r" state="M"/>
    <connection from="612" to="693" fromLane="0" toLane="0" via=":611_5_0" dir="s" state="M"/>
    <connection from="618" to="705" fromLane="0" toLane="0" via=":617_9_0" dir="r" state="m"/>
    <connection from="618" to="715" fromLane="0" toLane="0" via=":617_10_0" dir="s" state="m"/>
    <connection from="618" to="701" fromLane="0" toLane="0" via=":617_11_0" dir="l" state="m"/>
    <connection from="62" to="452" fromLane="0" toLane="0" via=":61_0_0" dir="l" state="M"/>
    <connection from="627" to="645" fromLane="0" toLane="0" via=":589_0_0" dir="s" state="M"/>
    <connection from="627" to="-590" fromLane="0" toLane="0" via=":589_1_0" dir="l" state="m"/>
    <connection from="645" to="745" fromLane="0" toLane="0" via=":644_3_0" dir="r" state="m"/>
    <connection from="645" to="751" fromLane="0" toLane="0" via=":644_4_0" dir="s" state="m"/>
    <connection from="645" to="739" fromLane="0" toLane="0" via=":644_5_0" dir="l" state="m"/>
    <connection from="646" to="-604" fromLane="0" toLane="0" via=":603_1_0" dir="l" state="M"/>
    <connection from="650" to="753" fromLane="0" toLane="0" via=":649_0_0" dir="r" state="M"/>
    <connection from="652" to="-739" fromLane="0" toLane="0" via=":651_3_0" dir="R" state="M"/>
    <connection from="652" to="833" fromLane="0" toLane="0" via=":651_4_0" dir="s" state="M"/>
    <connection from="652" to="755" fromLane="0" toLane="0" via=":651_5_0" dir="l" state="m"/>
    <connection from="66" to="566" fromLane="0" toLane="0" via=":65_1_0" dir="r" state="M"/>
    <connection from="693" to="841" fromLane="0" toLane="0" via=":692_2_0" dir="s" state="M"/>
    <connection from="693" to="843" fromLane="0" toLane="0" via=":692_3_0" dir="l" state="m"/>
    <connection from="699" to="-701" fromLane="0" toLane="0" via=":698_0_0" dir="s" state="M"/>
    <connection from="7" to="49" fromLane="0" toLane="0" via=":6_6_0" dir="r" state="m"/>
    <connection from="7" to="55" fromLane="0" toLane="0" via=":6_7_0" dir="R" state="m"/>
    <connection from="7" to="53" fromLane="0" toLane="0" via=":6_8_0" dir="l" state="m"/>
    <connection from="701" to="-699" fromLane="0" toLane="0" via=":698_1_0" dir="s" state="M"/>
    <connection from="705" to="849" fromLane="0" toLane="0" via=":704_0_0" dir="s" state="M"/>
    <connection from="705" to="847" fromLane="0" toLane="0" via=":704_1_0" dir="l" state="m"/>
    <connection from="71" to="428" fromLane="0" toLane="0" via=":70_1_0" dir="s" state="M"/>
    <connection from="715" to="853" fromLane="0" toLane="0" via=":714_1_0" dir="l" state="M"/>
    <connection from="729" to="-732" fromLane="0" toLane="0" via=":728_4_0" dir="r" state="M"/>
    <connection from="729" to="969" fromLane="0" toLane="0" via=":728_5_0" dir="s" state="M"/>
    <connection from="73" to="112" fromLane="0" toLane="0" via=":72_4_0" dir="r" state="M"/>
    <connection from="73" to="116" fromLane="0" toLane="0" via=":72_5_0" dir="R" state="M"/>
    <connection from="73" to="118" fromLane="0" toLane="0" via=":72_6_0" dir="s" state="M"/>
    <connection from="73" to="120" fromLane="0" toLane="0" via=":72_7_0" dir="l" state="m"/>
    <connection from="732" to="969" fromLane="0" toLane="0" via=":728_2_0" dir="r" state="m"/>
    <connection from="732" to="-729" fromLane="0" toLane="0" via=":728_3_0" dir="l" state="m"/>
    <connection from="739" to="833" fromLane="0" toLane="0" via=":651_0_0" dir="r" state="m"/>
    <connection from="739" to="755" fromLane="0" toLane="0" via=":651_1_0" dir="R" state="m"/>
    <connection from="739" to="-652" fromLane="0" toLane="0" via=":651_2_0" dir="s" state="m"/>
    <connection from="745" to="1007" fromLane="0" toLane="0" via=":744_2_0" dir="r" state="m"/>
    <connection from="745" to="1005" fromLane="0" toLane="0" via=":744_3_0" dir="l" state="m"/>
    <connection from="751" to="-1005" fromLane="0" toLane="0" via=":750_1_0" dir="r" state="M"/>
    <connection from="753" to="-755" fromLane="0" toLane="0" via=":752_1_0" dir="r" state="M"/>
    <connection from="755" to="-753" fromLane="0" toLane="0" via=":752_0_0" dir="l" state="M"/>
    <connection from="838" to="-858" fromLane="0" toLane="0" via=":837_0_0" dir="l" state="M"/>
    <connection from="85" to="433" fromLane="0" toLane="0" via=":84_2_0" dir="r" state="m"/>
    <connection from="85" to="-112" fromLane="0" toLane="0" via=":84_3_0" dir="l" state="m"/>
    <connection from="858" to="-838" fromLane="0" toLane="0" via=":837_1_0" dir="r" state="M"/>
    <connection from="89" to="261" fromLane="0" toLane="0" via=":88_1_0" dir="s" state="M"/>
    <connection from="9" to="56" fromLane="0" toLane="0" via=":8_2_0" dir="r" state="m"/>
    <connection from="9" to="-49" fromLane="0" toLane="0" via=":8_3_0" dir="l" state="m"/>

    <connection from=":1_0" to="3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1_1" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_2" to="9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="5" fromLane="0" toLane="0" via=":1_12_0" dir="l" state="m"/>
    <connection from=":1_12" to="5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_6" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_9" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_10" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_11" to="7" fromLane="0" toLane="0" via=":1_13_0" dir="L" state="m"/>
    <connection from=":1_13" to="7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":104_0" to="443" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":104_1" to="-105" fromLane="0" toLane="0" via=":104_6_0" dir="l" state="m"/>
    <connection from=":104_6" to="-105" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":104_2" to="392" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":104_3" to="443" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":104_4" to="-105" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":104_5" to="392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_0" to="-402" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="448" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_2" to="838" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_3" to="-12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_4" to="-402" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_5" to="448" fromLane="0" toLane="0" via=":11_12_0" dir="l" state="m"/>
    <connection from=":11_12" to="448" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_6" to="838" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_7" to="-12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_8" to="-402" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_9" to="448" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_10" to="838" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_11" to="-12" fromLane="0" toLane="0" via=":11_13_0" dir="l" state="m"/>
    <connection from=":11_13" to="-12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":117_0" to="234" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":117_1" to="-118" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_0" to="-234" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_1" to="257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_2" to="-227" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":119_3" to="249" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_4" to="-120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_5" to="-234" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":119_6" to="257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_7" to="-227" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_8" to="249" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_9" to="-120" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":119_10" to="-234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_11" to="257" fromLane="0" toLane="0" via=":119_20_0" dir="l" state="m"/>
    <connection from=":119_20" to="257" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_12" to="-227" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_13" to="249" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":119_14" to="-120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_15" to="-234" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_16" to="257" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_17" to="-227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_18" to="249" fromLane="0" toLane="0" via=":119_21_0" dir="L" state="m"/>
    <connection from=":119_21" to="249" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":119_19" to="-120" fromLane="0" toLane="0" via=":119_22_0" dir="l" state="m"/>
    <connection from=":119_22" to="-120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_3" to="32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_4" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="10" fromLane="0" toLane="0" via=":2_12_0" dir="l" state="m"/>
    <connection from=":2_12" to="10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_6" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_7" to="32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_8" to="12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_9" to="10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_10" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_11" to="32" fromLane="0" toLane="0" via=":2_13_0" dir="l" state="m"/>
    <connection from=":2_13" to="32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":248_0" to="-249" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":248_1" to="-265" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256_0" to="627" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":256_1" to="459" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256_2" to="402" fromLane="0" toLane="0" via=":256_12_0" dir="l" state="m"/>
    <connection from=":256_12" to="402" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256_3" to="-257" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256_4" to="627" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256_5" to="459" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256_6" to="402" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256_7" to="-257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256_8" to="627" fromLane="0" toLane="0" via=":256_13_0" dir="l" state="m"/>
    <connection from=":256_13" to="627" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256_9" to="459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256_10" to="402" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":256_11" to="-257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_0" to="390" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_1" to="-261" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_2" to="384" fromLane="0" toLane="0" via=":260_12_0" dir="l" state="m"/>
    <connection from=":260_12" to="384" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_3" to="378" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_4" to="390" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_5" to="-261" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_6" to="384" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_7" to="378" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_8" to="390" fromLane="0" toLane="0" via=":260_13_0" dir="l" state="m"/>
    <connection from=":260_13" to="390" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_9" to="-261" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_10" to="384" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_11" to="378" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_0" to="-32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_1" to="265" fromLane="0" toLane="0" via=":31_6_0" dir="l" state="m"/>
    <connection from=":31_6" to="265" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_2" to="227" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_3" to="-32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_4" to="265" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_5" to="227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_0" to="-34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_1" to="60" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":33_2" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_3" to="66" fromLane="0" toLane="0" via=":33_20_0" dir="l" state="m"/>
    <connection from=":33_20" to="66" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_4" to="59" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_5" to="-34" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":33_6" to="60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_7" to="62" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_8" to="66" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_9" to="59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_10" to="-34" fromLane="0" toLane="0" via=":33_21_0" dir="L" state="m"/>
    <connection from=":33_21" to="-34" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":33_11" to="60" fromLane="0" toLane="0" via=":33_22_0" dir="l" state="m"/>
    <connection from=":33_22" to="60" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_12" to="62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_13" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_14" to="59" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":33_15" to="-34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_16" to="60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_17" to="62" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":33_18" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_19" to="59" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":377_0" to="-378" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":377_1" to="415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":377_2" to="413" fromLane="0" toLane="0" via=":377_12_0" dir="l" state="m"/>
    <connection from=":377_12" to="413" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":377_3" to="407" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":377_4" to="-378" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":377_5" to="415" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":377_6" to="413" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":377_7" to="407" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":377_8" to="-378" fromLane="0" toLane="0" via=":377_13_0" dir="l" state="m"/>
    <connection from=":377_13" to="-378" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":377_9" to="415" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":377_10" to="413" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":377_11" to="407" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":389_0" to="-392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":389_1" to="-390" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_0" to="-40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_1" to="-59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_2" to="-56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_3" to="-40" fromLane="0" toLane="0" via=":39_6_0" dir="l" state="m"/>
    <connection from=":39_6" to="-40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":39_4" to="-59" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_5" to="-56" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="-10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_1" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_2" to="34" fromLane="0" toLane="0" via=":4_20_0" dir="L" state="m"/>
    <connection from=":4_20" to="34" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_3" to="40" fromLane="0" toLane="0" via=":4_21_0" dir="l" state="m"/>
    <connection from=":4_21" to="40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_4" to="-5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_5" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_6" to="48" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_7" to="34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_8" to="40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_9" to="-5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4_10" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_11" to="48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_12" to="34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_13" to="40" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4_14" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_15" to="-10" fromLane="0" toLane="0" via=":4_22_0" dir="l" state="m"/>
    <connection from=":4_22" to="-10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_16" to="48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_17" to="34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_18" to="40" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_19" to="-5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":406_0" to="-407" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":406_1" to="966" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":412_0" to="-413" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":412_1" to="729" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":414_0" to="438" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":414_1" to="-579" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":414_2" to="-415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":414_3" to="438" fromLane="0" toLane="0" via=":414_6_0" dir="l" state="m"/>
    <connection from=":414_6" to="438" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":414_4" to="-579" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":414_5" to="-415" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":427_0" to="-433" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":427_1" to="-428" fromLane="0" toLane="0" via=":427_6_0" dir="l" state="m"/>
    <connection from=":427_6" to="-428" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":427_2" to="-443" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":427_3" to="-433" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":427_4" to="-428" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":427_5" to="-443" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437_0" to="549" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437_1" to="465" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437_2" to="469" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":437_3" to="481" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":437_4" to="-438" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437_5" to="549" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437_6" to="465" fromLane="0" toLane="0" via=":437_20_0" dir="L" state="m"/>
    <connection from=":437_20" to="465" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":437_7" to="469" fromLane="0" toLane="0" via=":437_21_0" dir="l" state="m"/>
    <connection from=":437_21" to="469" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":437_8" to="481" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437_9" to="-438" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":437_10" to="549" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":437_11" to="465" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":437_12" to="469" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437_13" to="481" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":437_14" to="-438" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437_15" to="549" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":437_16" to="465" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437_17" to="469" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":437_18" to="481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437_19" to="-438" fromLane="0" toLane="0" via=":437_22_0" dir="l" state="m"/>
    <connection from=":437_22" to="-438" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":447_0" to="556" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":447_1" to="-448" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":447_2" to="-459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":447_3" to="556" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":447_4" to="-448" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":447_5" to="-459" fromLane="0" toLane="0" via=":447_6_0" dir="L" state="m"/>
    <connection from=":447_6" to="-459" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":451_0" to="-452" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":451_1" to="564" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":451_2" to="560" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":451_3" to="-452" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":451_4" to="564" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":451_5" to="560" fromLane="0" toLane="0" via=":451_6_0" dir="l" state="m"/>
    <connection from=":451_6" to="560" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":464_0" to="576" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":464_1" to="-465" fromLane="0" toLane="0" via=":464_6_0" dir="l" state="m"/>
    <connection from=":464_6" to="-465" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":464_2" to="577" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":464_3" to="576" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":464_4" to="-465" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":464_5" to="577" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":468_0" to="-469" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":468_1" to="-576" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_2" to="972" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":468_3" to="998" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":468_4" to="-469" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":468_5" to="-576" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_6" to="972" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_7" to="998" fromLane="0" toLane="0" via=":468_12_0" dir="L" state="m"/>
    <connection from=":468_12" to="998" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":468_8" to="-469" fromLane="0" toLane="0" via=":468_13_0" dir="l" state="m"/>
    <connection from=":468_13" to="-469" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":468_9" to="-576" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":468_10" to="972" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":468_11" to="998" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_0" to="858" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_1" to="-60" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_2" to="-48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_3" to="858" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_4" to="-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_5" to="-48" fromLane="0" toLane="0" via=":47_6_0" dir="l" state="m"/>
    <connection from=":47_6" to="-48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":480_0" to="579" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":480_1" to="-481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_2" to="732" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480_3" to="579" fromLane="0" toLane="0" via=":480_6_0" dir="l" state="m"/>
    <connection from=":480_6" to="579" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":480_4" to="-481" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":480_5" to="732" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_0" to="73" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_1" to="-53" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":52_2" to="71" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_3" to="85" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_4" to="73" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":52_5" to="-53" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_6" to="71" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_7" to="85" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":52_8" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_9" to="-53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_10" to="71" fromLane="0" toLane="0" via=":52_12_0" dir="L" state="m"/>
    <connection from=":52_12" to="71" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":52_11" to="85" fromLane="0" toLane="0" via=":52_13_0" dir="l" state="m"/>
    <connection from=":52_13" to="85" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_0" to="-55" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_1" to="87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_2" to="89" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_3" to="105" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_4" to="-55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_5" to="87" fromLane="0" toLane="0" via=":54_12_0" dir="l" state="m"/>
    <connection from=":54_12" to="87" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_6" to="89" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_7" to="105" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_8" to="-55" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_9" to="87" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_10" to="89" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_11" to="105" fromLane="0" toLane="0" via=":54_13_0" dir="l" state="m"/>
    <connection from=":54_13" to="105" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":548_0" to="-577" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":548_1" to="-549" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":555_0" to="600" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":555_1" to="604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":555_2" to="-556" fromLane="0" toLane="0" via=":555_12_0" dir="l" state="m"/>
    <connection from=":555_12" to="-556" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":555_3" to="590" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":555_4" to="600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":555_5" to="604" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":555_6" to="-556" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":555_7" to="590" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":555_8" to="600" fromLane="0" toLane="0" via=":555_13_0" dir="l" state="m"/>
    <connection from=":555_13" to="600" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":555_9" to="604" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":555_10" to="-556" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":555_11" to="590" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":559_0" to="-560" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":559_1" to="612" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":559_2" to="-566" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":559_3" to="-560" fromLane="0" toLane="0" via=":559_6_0" dir="l" state="m"/>
    <connection from=":559_6" to="-560" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":559_4" to="612" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":559_5" to="-566" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":563_0" to="620" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":563_1" to="614" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":563_2" to="618" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":563_3" to="-564" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":563_4" to="620" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":563_5" to="614" fromLane="0" toLane="0" via=":563_12_0" dir="l" state="m"/>
    <connection from=":563_12" to="614" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":563_6" to="618" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":563_7" to="-564" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":563_8" to="620" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":563_9" to="614" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":563_10" to="618" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":563_11" to="-564" fromLane="0" toLane="0" via=":563_13_0" dir="l" state="m"/>
    <connection from=":563_13" to="-564" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":589_0" to="645" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":589_1" to="-590" fromLane="0" toLane="0" via=":589_6_0" dir="l" state="m"/>
    <connection from=":589_6" to="-590" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":589_2" to="-627" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":589_3" to="645" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":589_4" to="-590" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":589_5" to="-627" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_0" to="688" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":599_1" to="650" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":599_2" to="656" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_3" to="646" fromLane="0" toLane="0" via=":599_30_0" dir="L" state="m"/>
    <connection from=":599_30" to="646" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":599_4" to="-600" fromLane="0" toLane="0" via=":599_31_0" dir="l" state="m"/>
    <connection from=":599_31" to="-600" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":599_5" to="652" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":599_6" to="688" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":599_7" to="650" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_8" to="656" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":599_9" to="646" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":599_10" to="-600" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":599_11" to="652" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":599_12" to="688" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_13" to="650" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":599_14" to="656" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":599_15" to="646" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":599_16" to="-600" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":599_17" to="652" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_18" to="688" fromLane="0" toLane="0" via=":599_32_0" dir="L" state="m"/>
    <connection from=":599_32" to="688" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":599_19" to="650" fromLane="0" toLane="0" via=":599_33_0" dir="l" state="m"/>
    <connection from=":599_33" to="650" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":599_20" to="656" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":599_21" to="646" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":599_22" to="-600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_23" to="652" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":599_24" to="688" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":599_25" to="650" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":599_26" to="656" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":599_27" to="646" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":599_28" to="-600" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":599_29" to="652" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_0" to="53" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="-7" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":6_2" to="49" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_3" to="55" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_4" to="53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_5" to="-7" fromLane="0" toLane="0" via=":6_12_0" dir="l" state="m"/>
    <connection from=":6_12" to="-7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_6" to="49" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_7" to="55" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":6_8" to="53" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_9" to="-7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_10" to="49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_11" to="55" fromLane="0" toLane="0" via=":6_13_0" dir="l" state="m"/>
    <connection from=":6_13" to="55" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":603_0" to="-646" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":603_1" to="-604" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":61_0" to="452" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":61_1" to="-62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":611_0" to="-612" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":611_1" to="699" fromLane="0" toLane="0" via=":611_6_0" dir="l" state="m"/>
    <connection from=":611_6" to="699" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":611_2" to="693" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":611_3" to="-612" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":611_4" to="699" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":611_5" to="693" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":617_0" to="-618" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":617_1" to="705" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":617_2" to="715" fromLane="0" toLane="0" via=":617_12_0" dir="l" state="m"/>
    <connection from=":617_12" to="715" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":617_3" to="701" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":617_4" to="-618" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":617_5" to="705" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":617_6" to="715" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":617_7" to="701" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":617_8" to="-618" fromLane="0" toLane="0" via=":617_13_0" dir="l" state="m"/>
    <connection from=":617_13" to="-618" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":617_9" to="705" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":617_10" to="715" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":617_11" to="701" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":644_0" to="751" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":644_1" to="739" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":644_2" to="-645" fromLane="0" toLane="0" via=":644_12_0" dir="l" state="m"/>
    <connection from=":644_12" to="-645" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":644_3" to="745" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":644_4" to="751" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":644_5" to="739" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":644_6" to="-645" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":644_7" to="745" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":644_8" to="751" fromLane="0" toLane="0" via=":644_13_0" dir="l" state="m"/>
    <connection from=":644_13" to="751" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":644_9" to="739" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":644_10" to="-645" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":644_11" to="745" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":649_0" to="753" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":649_1" to="-650" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":65_0" to="-66" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":65_1" to="566" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":651_0" to="833" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":651_1" to="755" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":651_2" to="-652" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":651_3" to="-739" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":651_4" to="833" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":651_5" to="755" fromLane="0" toLane="0" via=":651_12_0" dir="l" state="m"/>
    <connection from=":651_12" to="755" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":651_6" to="-652" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":651_7" to="-739" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":651_8" to="833" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":651_9" to="755" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":651_10" to="-652" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":651_11" to="-739" fromLane="0" toLane="0" via=":651_13_0" dir="l" state="m"/>
    <connection from=":651_13" to="-739" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":692_0" to="843" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":692_1" to="-693" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_2" to="841" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":692_3" to="843" fromLane="0" toLane="0" via=":692_6_0" dir="l" state="m"/>
    <connection from=":692_6" to="843" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":692_4" to="-693" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":692_5" to="841" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":698_0" to="-701" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":698_1" to="-699" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_0" to="-71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_1" to="428" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":704_0" to="849" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":704_1" to="847" fromLane="0" toLane="0" via=":704_6_0" dir="l" state="m"/>
    <connection from=":704_6" to="847" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":704_2" to="-705" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":704_3" to="849" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":704_4" to="847" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":704_5" to="-705" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":714_0" to="-715" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":714_1" to="853" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_0" to="116" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_1" to="118" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":72_2" to="120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_3" to="-73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_4" to="112" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_5" to="116" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":72_6" to="118" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_7" to="120" fromLane="0" toLane="0" via=":72_20_0" dir="l" state="m"/>
    <connection from=":72_20" to="120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_8" to="-73" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_9" to="112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_10" to="116" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":72_11" to="118" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_12" to="120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_13" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_14" to="112" fromLane="0" toLane="0" via=":72_21_0" dir="L" state="m"/>
    <connection from=":72_21" to="112" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":72_15" to="116" fromLane="0" toLane="0" via=":72_22_0" dir="l" state="m"/>
    <connection from=":72_22" to="116" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_16" to="118" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_17" to="120" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":72_18" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_19" to="112" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":728_0" to="-729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":728_1" to="-732" fromLane="0" toLane="0" via=":728_6_0" dir="l" state="m"/>
    <connection from=":728_6" to="-732" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":728_2" to="969" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":728_3" to="-729" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":728_4" to="-732" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":728_5" to="969" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":744_0" to="1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":744_1" to="-745" fromLane="0" toLane="0" via=":744_6_0" dir="l" state="m"/>
    <connection from=":744_6" to="-745" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":744_2" to="1007" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":744_3" to="1005" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":744_4" to="-745" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":744_5" to="1007" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":750_0" to="-751" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":750_1" to="-1005" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":752_0" to="-753" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":752_1" to="-755" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_0" to="-49" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":8_1" to="-9" fromLane="0" toLane="0" via=":8_6_0" dir="l" state="m"/>
    <connection from=":8_6" to="-9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_2" to="56" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_3" to="-49" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_4" to="-9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_5" to="56" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":837_0" to="-858" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":837_1" to="-838" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_0" to="-112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_1" to="-85" fromLane="0" toLane="0" via=":84_6_0" dir="l" state="m"/>
    <connection from=":84_6" to="-85" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_2" to="433" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_3" to="-112" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_4" to="-85" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_5" to="433" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":88_0" to="-89" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":88_1" to="261" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
