<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="922.25,603.82" convBoundary="0.00,0.00,1642.25,1533.98" origBoundary="-922.25,-603.82,720.01,930.16" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="12.00" length="20.26" width="3.40" shape="933.05,603.32 930.05,605.82 927.43,609.53 925.18,614.45 923.31,620.58"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="12.00" length="26.26" width="3.40" shape="933.05,603.32 926.92,606.64 921.09,609.17 915.09,611.28 908.41,613.35"/>
        <lane id=":1_1_1" index="1" speed="12.00" length="26.26" width="3.40" shape="931.31,600.40 925.29,603.67 919.73,606.08 913.98,608.07 907.42,610.10"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="10.96" length="4.95" width="3.40" shape="931.31,600.40 926.64,602.06"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" speed="10.96" length="18.21" width="3.40" shape="926.64,602.06 926.52,602.10 921.54,601.61 916.36,598.93 910.99,594.06"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="8.58" length="13.84" width="3.40" shape="916.00,589.46 919.44,592.72 922.56,594.66 925.35,595.27 927.83,594.56"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="12.00" length="33.36" width="3.40" shape="916.00,589.46 920.91,596.26 923.76,603.71 924.56,611.82 923.31,620.58"/>
        <lane id=":1_5_1" index="1" speed="12.00" length="30.00" width="3.40" shape="913.50,591.76 917.89,597.85 920.43,604.55 921.14,611.85 920.01,619.76"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="9.18" length="25.39" width="3.40" shape="913.50,591.76 917.55,597.74 917.89,602.79 914.52,606.91 907.42,610.10"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="6.07" length="10.26" width="3.40" shape="905.45,603.59 908.47,602.28 909.99,600.63 909.99,598.66 908.48,596.35"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="12.00" length="24.62" width="3.40" shape="905.45,603.59 911.77,601.67 917.00,599.90 922.05,597.72 927.83,594.56"/>
        <lane id=":1_9_1" index="1" speed="12.00" length="24.62" width="3.40" shape="906.44,606.84 912.88,604.87 918.37,602.99 923.67,600.69 929.57,597.48"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="9.02" length="5.98" width="3.40" shape="906.44,606.84 912.34,605.87"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" speed="9.02" length="19.80" width="3.40" shape="912.34,605.87 914.10,605.58 918.92,607.31 920.89,612.04 920.01,619.76"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="5.74" length="9.50" width="3.40" shape="913.41,618.11 913.74,615.26 913.01,613.52 911.24,612.88 908.41,613.35"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="12.00" length="23.27" width="3.40" shape="913.41,618.11 914.31,611.92 913.79,606.24 911.85,601.05 908.48,596.35"/>
        <lane id=":1_13_1" index="1" speed="12.00" length="26.64" width="3.40" shape="916.71,618.93 917.73,611.89 917.11,605.39 914.87,599.45 910.99,594.06"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="12.00" length="25.61" width="3.40" shape="916.71,618.93 919.03,611.51 921.95,605.46 925.46,600.79 929.57,597.48"/>
    </edge>
    <edge id=":102_0" function="internal">
        <lane id=":102_0_0" index="0" speed="12.00" length="18.64" width="3.40" shape="906.14,928.56 900.87,929.22 897.52,930.89 894.51,933.53 890.25,937.12"/>
    </edge>
    <edge id=":102_1" function="internal">
        <lane id=":102_1_0" index="0" speed="12.00" length="23.28" width="3.40" shape="906.14,928.56 899.65,928.18 894.43,926.86 889.37,924.76 883.33,922.06"/>
        <lane id=":102_1_1" index="1" speed="12.00" length="23.28" width="3.40" shape="906.07,925.16 899.80,924.83 895.07,923.60 890.48,921.59 884.67,918.93"/>
    </edge>
    <edge id=":102_3" function="internal">
        <lane id=":102_3_0" index="0" speed="12.00" length="20.44" width="3.40" shape="887.34,912.68 892.65,915.21 896.34,917.03 900.18,918.09 905.93,918.36"/>
        <lane id=":102_3_1" index="1" speed="12.00" length="20.44" width="3.40" shape="886.01,915.80 891.60,918.43 895.70,920.34 899.95,921.47 906.00,921.76"/>
    </edge>
    <edge id=":102_5" function="internal">
        <lane id=":102_5_0" index="0" speed="9.02" length="7.37" width="3.40" shape="886.01,915.80 892.33,919.57"/>
    </edge>
    <edge id=":102_9" function="internal">
        <lane id=":102_9_0" index="0" speed="9.02" length="18.20" width="3.40" shape="892.33,919.57 892.61,919.73 895.17,924.14 893.71,929.03 888.21,934.40"/>
    </edge>
    <edge id=":102_6" function="internal">
        <lane id=":102_6_0" index="0" speed="5.75" length="9.48" width="3.40" shape="884.15,928.95 886.18,926.96 886.73,925.15 885.77,923.51 883.33,922.06"/>
    </edge>
    <edge id=":102_7" function="internal">
        <lane id=":102_7_0" index="0" speed="12.00" length="23.75" width="3.40" shape="884.15,928.95 889.53,924.80 894.29,921.49 899.43,919.26 905.93,918.36"/>
        <lane id=":102_7_1" index="1" speed="12.00" length="23.75" width="3.40" shape="886.18,931.67 891.25,927.63 895.35,924.55 899.81,922.55 906.00,921.76"/>
    </edge>
    <edge id=":110_0" function="internal">
        <lane id=":110_0_0" index="0" speed="9.01" length="28.78" width="3.40" shape="859.25,356.49 851.38,356.62 845.92,353.07 843.75,346.94 845.74,339.31"/>
        <lane id=":110_0_1" index="1" speed="8.39" length="24.71" width="3.40" shape="858.38,353.20 850.62,354.34 846.43,352.68 845.79,348.21 848.72,340.93"/>
    </edge>
    <edge id=":110_2" function="internal">
        <lane id=":110_2_0" index="0" speed="4.22" length="4.94" width="3.40" shape="854.70,344.18 854.11,345.63 854.24,346.53 855.08,346.86 856.63,346.63"/>
        <lane id=":110_2_1" index="1" speed="6.64" length="14.83" width="3.40" shape="851.71,342.56 849.95,346.92 850.33,349.60 852.85,350.60 857.50,349.92"/>
    </edge>
    <edge id=":124_0" function="internal">
        <lane id=":124_0_0" index="0" speed="6.10" length="9.27" width="3.40" shape="939.89,199.90 937.73,198.38 935.76,198.07 933.99,198.98 932.41,201.10"/>
    </edge>
    <edge id=":124_1" function="internal">
        <lane id=":124_1_0" index="0" speed="9.30" length="22.26" width="3.40" shape="942.22,197.43 938.21,192.44 936.99,187.68 938.58,183.15 942.97,178.85"/>
    </edge>
    <edge id=":124_2" function="internal">
        <lane id=":124_2_0" index="0" speed="6.35" length="9.71" width="3.40" shape="946.95,184.36 945.11,186.20 944.48,188.17 945.07,190.26 946.89,192.49"/>
    </edge>
    <edge id=":124_3" function="internal">
        <lane id=":124_3_0" index="0" speed="12.00" length="23.20" width="3.40" shape="946.95,184.36 941.93,188.21 938.43,191.63 935.56,195.60 932.41,201.10"/>
        <lane id=":124_3_1" index="1" speed="12.00" length="23.20" width="3.40" shape="944.96,181.61 939.78,185.63 935.94,189.44 932.72,193.80 929.42,199.48"/>
    </edge>
    <edge id=":124_5" function="internal">
        <lane id=":124_5_0" index="0" speed="12.00" length="26.20" width="3.40" shape="923.45,196.23 927.06,190.20 930.96,185.06 935.49,180.47 940.98,176.09"/>
        <lane id=":124_5_1" index="1" speed="12.00" length="26.20" width="3.40" shape="926.43,197.85 929.89,192.00 933.45,187.25 937.64,183.05 942.97,178.85"/>
    </edge>
    <edge id=":124_7" function="internal">
        <lane id=":124_7_0" index="0" speed="9.14" length="6.41" width="3.40" shape="926.43,197.85 930.26,192.71"/>
    </edge>
    <edge id=":124_8" function="internal">
        <lane id=":124_8_0" index="0" speed="9.14" length="16.05" width="3.40" shape="930.26,192.71 934.55,190.52 939.32,191.27 944.56,194.96"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" speed="12.00" length="27.06" width="3.40" shape="892.70,776.29 885.56,775.61 878.97,774.00 872.66,771.46 866.39,767.95"/>
        <lane id=":14_0_1" index="1" speed="12.00" length="27.06" width="3.40" shape="892.81,772.90 885.94,772.29 879.93,770.87 874.21,768.51 868.21,765.07"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" speed="9.32" length="6.23" width="3.40" shape="892.81,772.90 886.69,771.75"/>
    </edge>
    <edge id=":14_8" function="internal">
        <lane id=":14_8_0" index="0" speed="9.32" length="16.53" width="3.40" shape="886.69,771.75 882.86,768.78 881.31,764.00 882.05,757.38"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" speed="6.39" length="10.00" width="3.40" shape="888.64,759.04 888.27,762.05 888.88,764.23 890.47,765.58 893.03,766.10"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" speed="9.09" length="23.06" width="3.40" shape="885.35,758.21 882.84,764.37 879.15,767.57 874.27,767.80 868.21,765.07"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" speed="6.01" length="9.30" width="3.40" shape="871.84,759.33 874.28,760.43 876.25,760.33 877.74,759.04 878.75,756.56"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" speed="12.00" length="23.53" width="3.40" shape="871.84,759.33 877.31,762.59 881.86,764.60 886.69,765.66 893.03,766.10"/>
        <lane id=":14_6_1" index="1" speed="12.00" length="23.53" width="3.40" shape="870.02,762.20 875.76,765.55 880.89,767.73 886.32,768.97 892.92,769.50"/>
    </edge>
    <edge id=":182_0" function="internal">
        <lane id=":182_0_0" index="0" speed="10.84" length="6.56" width="3.40" shape="996.54,421.28 995.47,423.26 994.51,424.51 993.25,425.45 991.26,426.50"/>
        <lane id=":182_0_1" index="1" speed="9.23" length="6.56" width="3.40" shape="993.51,419.73 992.75,421.14 992.06,422.04 991.16,422.71 989.74,423.46"/>
    </edge>
    <edge id=":182_2" function="internal">
        <lane id=":182_2_0" index="0" speed="4.56" length="2.19" width="3.40" shape="986.70,417.38 986.99,417.23 987.17,417.10 987.30,416.92 987.46,416.63"/>
        <lane id=":182_2_1" index="1" speed="7.28" length="2.19" width="3.40" shape="988.22,420.42 989.07,419.97 989.61,419.57 990.02,419.03 990.48,418.18"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" speed="11.10" length="15.65" width="3.40" shape="1244.07,353.09 1238.84,353.15 1234.66,353.80 1231.52,355.07 1229.43,356.94"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" speed="12.00" length="34.68" width="3.40" shape="1244.07,353.09 1235.94,351.59 1228.80,347.83 1222.64,341.83 1217.47,333.57"/>
        <lane id=":19_1_1" index="1" speed="12.00" length="31.05" width="3.40" shape="1244.22,349.70 1237.02,348.34 1230.67,344.95 1225.17,339.52 1220.51,332.05"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" speed="9.44" length="26.20" width="3.40" shape="1244.22,349.70 1237.38,347.94 1234.01,343.79 1233.75,337.77 1236.23,330.41"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" speed="6.63" length="12.21" width="3.40" shape="1242.37,333.33 1240.85,337.41 1240.70,340.37 1241.92,342.20 1244.51,342.90"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" speed="12.00" length="26.66" width="3.40" shape="1242.37,333.33 1239.36,339.69 1236.49,345.48 1233.32,351.10 1229.43,356.94"/>
        <lane id=":19_5_1" index="1" speed="12.00" length="26.66" width="3.40" shape="1239.30,331.87 1236.34,338.15 1233.58,343.76 1230.52,349.19 1226.67,354.95"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" speed="8.53" length="3.68" width="3.40" shape="1239.30,331.87 1237.03,334.76"/>
    </edge>
    <edge id=":19_16" function="internal">
        <lane id=":19_16_0" index="0" speed="8.53" length="20.77" width="3.40" shape="1237.03,334.76 1235.13,337.19 1229.97,339.00 1224.78,337.29 1220.51,332.05"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" speed="5.63" length="9.71" width="3.40" shape="1226.60,329.02 1228.26,331.53 1229.91,332.35 1231.54,331.49 1233.15,328.95"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" speed="12.00" length="23.81" width="3.40" shape="1226.60,329.02 1230.22,334.91 1234.42,339.19 1239.18,341.85 1244.51,342.90"/>
        <lane id=":19_9_1" index="1" speed="12.00" length="27.43" width="3.40" shape="1223.55,330.53 1227.70,337.21 1232.54,342.07 1238.10,345.10 1244.37,346.30"/>
    </edge>
    <edge id=":19_11" function="internal">
        <lane id=":19_11_0" index="0" speed="12.00" length="25.67" width="3.40" shape="1223.55,330.53 1226.93,338.44 1228.57,345.14 1228.49,350.64 1226.67,354.95"/>
    </edge>
    <edge id=":19_12" function="internal">
        <lane id=":19_12_0" index="0" speed="11.26" length="18.36" width="3.40" shape="1221.16,350.96 1222.04,348.35 1221.71,344.58 1220.19,339.65 1217.47,333.57"/>
    </edge>
    <edge id=":19_13" function="internal">
        <lane id=":19_13_0" index="0" speed="12.00" length="25.42" width="3.40" shape="1221.16,350.96 1224.91,345.38 1227.75,340.31 1230.30,335.06 1233.15,328.95"/>
        <lane id=":19_13_1" index="1" speed="12.00" length="25.42" width="3.40" shape="1223.92,352.95 1227.71,347.28 1230.66,342.03 1233.32,336.60 1236.23,330.41"/>
    </edge>
    <edge id=":19_15" function="internal">
        <lane id=":19_15_0" index="0" speed="12.00" length="3.87" width="3.40" shape="1223.92,352.95 1226.70,350.26"/>
    </edge>
    <edge id=":19_17" function="internal">
        <lane id=":19_17_0" index="0" speed="12.00" length="18.46" width="3.40" shape="1226.70,350.26 1227.18,349.79 1231.68,347.63 1237.41,346.47 1244.37,346.30"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="9.26" length="23.41" width="3.40" shape="831.23,512.06 827.45,506.53 826.76,501.58 829.17,497.19 834.68,493.38"/>
        <lane id=":2_0_1" index="1" speed="7.91" length="16.72" width="3.40" shape="833.74,509.77 831.04,505.82 830.55,502.28 832.27,499.14 836.20,496.42"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="4.03" length="3.34" width="3.40" shape="839.24,502.50 838.46,503.05 838.11,503.67 838.21,504.38 838.75,505.17"/>
        <lane id=":2_2_1" index="1" speed="6.28" length="10.03" width="3.40" shape="837.72,499.46 835.36,501.10 834.33,502.97 834.62,505.10 836.24,507.47"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="12.00" length="35.46" width="3.40" shape="1371.58,545.00 1370.92,553.38 1367.74,560.91 1362.05,567.61 1353.83,573.46"/>
        <lane id=":21_0_1" index="1" speed="12.00" length="31.64" width="3.40" shape="1368.19,545.23 1367.58,552.62 1364.71,559.29 1359.56,565.25 1352.14,570.51"/>
    </edge>
    <edge id=":21_2" function="internal">
        <lane id=":21_2_0" index="0" speed="9.47" length="7.34" width="3.40" shape="1368.19,545.23 1367.14,552.28 1366.99,552.43"/>
    </edge>
    <edge id=":21_8" function="internal">
        <lane id=":21_8_0" index="0" speed="9.47" length="19.32" width="3.40" shape="1366.99,552.43 1363.23,556.02 1357.09,556.81 1349.37,554.99"/>
    </edge>
    <edge id=":21_3" function="internal">
        <lane id=":21_3_0" index="0" speed="6.69" length="12.60" width="3.40" shape="1351.69,548.59 1356.11,549.80 1359.20,549.72 1360.97,548.35 1361.41,545.69"/>
    </edge>
    <edge id=":21_4" function="internal">
        <lane id=":21_4_0" index="0" speed="8.48" length="24.56" width="3.40" shape="1350.53,551.79 1356.19,555.49 1358.41,560.54 1357.09,565.90 1352.14,570.51"/>
    </edge>
    <edge id=":21_5" function="internal">
        <lane id=":21_5_0" index="0" speed="5.61" length="9.79" width="3.40" shape="1348.76,564.61 1351.22,562.78 1351.95,561.10 1350.94,559.56 1348.21,558.18"/>
    </edge>
    <edge id=":21_6" function="internal">
        <lane id=":21_6_0" index="0" speed="12.00" length="24.02" width="3.40" shape="1348.76,564.61 1354.58,560.54 1358.63,556.04 1360.90,551.09 1361.41,545.69"/>
        <lane id=":21_6_1" index="1" speed="12.00" length="27.83" width="3.40" shape="1350.45,567.56 1357.07,562.90 1361.67,557.66 1364.24,551.85 1364.80,545.46"/>
    </edge>
    <edge id=":290_0" function="internal">
        <lane id=":290_0_0" index="0" speed="5.97" length="9.32" width="3.40" shape="748.39,864.27 745.78,863.56 743.87,863.97 742.64,865.50 742.11,868.15"/>
    </edge>
    <edge id=":290_1" function="internal">
        <lane id=":290_1_0" index="0" speed="12.00" length="24.80" width="3.40" shape="748.39,864.27 742.26,861.78 737.00,860.08 731.60,858.95 725.04,858.17"/>
        <lane id=":290_1_1" index="1" speed="12.00" length="24.80" width="3.40" shape="749.73,861.14 743.44,858.61 737.82,856.82 732.06,855.60 725.34,854.78"/>
    </edge>
    <edge id=":290_3" function="internal">
        <lane id=":290_3_0" index="0" speed="12.00" length="25.48" width="3.40" shape="749.73,861.14 743.73,857.79 739.23,853.50 736.21,848.27 734.68,842.10"/>
    </edge>
    <edge id=":290_4" function="internal">
        <lane id=":290_4_0" index="0" speed="11.53" length="18.34" width="3.40" shape="741.43,841.30 742.53,845.66 744.73,849.38 748.02,852.46 752.40,854.89"/>
    </edge>
    <edge id=":290_5" function="internal">
        <lane id=":290_5_0" index="0" speed="12.00" length="26.60" width="3.40" shape="741.43,841.30 742.12,848.28 742.43,854.70 742.42,861.14 742.11,868.15"/>
        <lane id=":290_5_1" index="1" speed="12.00" length="26.60" width="3.40" shape="738.05,841.70 738.74,848.59 739.05,854.81 739.03,861.03 738.72,867.95"/>
    </edge>
    <edge id=":290_7" function="internal">
        <lane id=":290_7_0" index="0" speed="9.18" length="6.21" width="3.40" shape="738.05,841.70 737.90,847.91"/>
    </edge>
    <edge id=":290_16" function="internal">
        <lane id=":290_16_0" index="0" speed="9.18" length="15.75" width="3.40" shape="737.90,847.91 735.73,852.16 731.54,854.45 725.34,854.78"/>
    </edge>
    <edge id=":290_8" function="internal">
        <lane id=":290_8_0" index="0" speed="6.18" length="9.25" width="3.40" shape="725.95,848.01 728.56,847.87 730.32,846.91 731.23,845.12 731.30,842.50"/>
    </edge>
    <edge id=":290_9" function="internal">
        <lane id=":290_9_0" index="0" speed="12.00" length="26.93" width="3.40" shape="725.95,848.01 732.99,848.91 739.46,850.31 745.79,852.28 752.40,854.89"/>
        <lane id=":290_9_1" index="1" speed="12.00" length="26.93" width="3.40" shape="725.64,851.40 732.53,852.26 738.64,853.57 744.62,855.45 751.07,858.02"/>
    </edge>
    <edge id=":290_11" function="internal">
        <lane id=":290_11_0" index="0" speed="10.36" length="23.88" width="3.40" shape="725.64,851.40 731.70,852.90 735.90,856.16 738.24,861.18 738.72,867.95"/>
    </edge>
    <edge id=":290_12" function="internal">
        <lane id=":290_12_0" index="0" speed="7.83" length="13.16" width="3.40" shape="731.93,867.55 731.69,863.69 730.46,860.85 728.25,859.01 725.04,858.17"/>
    </edge>
    <edge id=":290_13" function="internal">
        <lane id=":290_13_0" index="0" speed="12.00" length="25.39" width="3.40" shape="731.93,867.55 732.24,860.82 732.28,855.01 731.98,849.20 731.30,842.50"/>
        <lane id=":290_13_1" index="1" speed="12.00" length="25.39" width="3.40" shape="735.32,867.75 735.63,860.93 735.66,854.91 735.36,848.89 734.68,842.10"/>
    </edge>
    <edge id=":290_15" function="internal">
        <lane id=":290_15_0" index="0" speed="9.07" length="5.27" width="3.40" shape="735.32,867.75 736.36,862.58"/>
    </edge>
    <edge id=":290_17" function="internal">
        <lane id=":290_17_0" index="0" speed="9.07" length="18.09" width="3.40" shape="736.36,862.58 736.66,861.11 739.73,857.28 744.53,856.25 751.07,858.02"/>
    </edge>
    <edge id=":302_0" function="internal">
        <lane id=":302_0_0" index="0" speed="12.00" length="24.32" width="3.40" shape="744.05,1046.22 738.72,1050.08 734.32,1053.29 730.16,1056.77 725.57,1061.43"/>
        <lane id=":302_0_1" index="1" speed="12.00" length="24.32" width="3.40" shape="742.01,1043.50 736.61,1047.42 732.04,1050.78 727.71,1054.42 723.05,1059.15"/>
    </edge>
    <edge id=":302_2" function="internal">
        <lane id=":302_2_0" index="0" speed="8.48" length="3.79" width="3.40" shape="742.01,1043.50 738.54,1045.01"/>
    </edge>
    <edge id=":302_9" function="internal">
        <lane id=":302_9_0" index="0" speed="8.48" length="20.77" width="3.40" shape="738.54,1045.01 735.81,1046.20 730.37,1045.29 726.62,1041.25 725.47,1034.58"/>
    </edge>
    <edge id=":302_3" function="internal">
        <lane id=":302_3_0" index="0" speed="5.61" length="9.79" width="3.40" shape="732.26,1034.98 732.45,1038.04 733.46,1039.57 735.29,1039.57 737.95,1038.05"/>
    </edge>
    <edge id=":302_4" function="internal">
        <lane id=":302_4_0" index="0" speed="12.00" length="26.78" width="3.40" shape="732.26,1034.98 731.91,1042.28 731.21,1049.17 729.36,1055.57 725.57,1061.43"/>
        <lane id=":302_4_1" index="1" speed="12.00" length="26.78" width="3.40" shape="728.87,1034.78 728.65,1041.76 728.25,1047.93 726.70,1053.62 723.05,1059.15"/>
    </edge>
    <edge id=":302_6" function="internal">
        <lane id=":302_6_0" index="0" speed="12.00" length="21.37" width="3.40" shape="718.00,1054.59 721.39,1049.71 722.34,1045.45 722.14,1040.71 722.08,1034.38"/>
    </edge>
    <edge id=":302_7" function="internal">
        <lane id=":302_7_0" index="0" speed="12.00" length="25.63" width="3.40" shape="718.00,1054.59 722.82,1049.72 727.48,1045.78 732.39,1042.11 737.95,1038.05"/>
        <lane id=":302_7_1" index="1" speed="12.00" length="25.63" width="3.40" shape="720.53,1056.87 725.27,1052.07 729.76,1048.28 734.50,1044.77 739.98,1040.77"/>
    </edge>
    <edge id=":304_0" function="internal">
        <lane id=":304_0_0" index="0" speed="4.05" length="2.36" width="3.40" shape="1407.71,736.00 1407.31,735.51 1406.84,735.22 1406.30,735.15 1405.68,735.28"/>
        <lane id=":304_0_1" index="1" speed="6.31" length="7.07" width="3.40" shape="1410.62,734.24 1409.43,732.77 1408.02,731.92 1406.39,731.68 1404.54,732.07"/>
    </edge>
    <edge id=":304_2" function="internal">
        <lane id=":304_2_0" index="0" speed="9.31" length="16.50" width="3.40" shape="1402.27,725.66 1406.59,724.76 1410.39,725.31 1413.67,727.29 1416.44,730.73"/>
        <lane id=":304_2_1" index="1" speed="7.95" length="11.78" width="3.40" shape="1403.41,728.87 1406.49,728.22 1409.20,728.61 1411.55,730.03 1413.53,732.49"/>
    </edge>
    <edge id=":327_0" function="internal">
        <lane id=":327_0_0" index="0" speed="9.06" length="27.94" width="3.40" shape="1241.16,1084.34 1246.70,1089.70 1248.14,1095.79 1245.56,1101.49 1239.08,1105.69"/>
        <lane id=":327_0_1" index="1" speed="8.24" length="22.83" width="3.40" shape="1239.39,1087.24 1244.97,1091.63 1246.58,1095.64 1244.23,1099.26 1237.91,1102.49"/>
    </edge>
    <edge id=":327_2" function="internal">
        <lane id=":327_2_0" index="0" speed="4.16" length="4.57" width="3.40" shape="1235.57,1096.11 1236.83,1095.46 1237.31,1094.74 1236.98,1093.94 1235.87,1093.06"/>
        <lane id=":327_2_1" index="1" speed="6.53" length="13.70" width="3.40" shape="1236.74,1099.30 1240.53,1097.36 1241.94,1095.19 1240.98,1092.79 1237.63,1090.15"/>
    </edge>
    <edge id=":333_0" function="internal">
        <lane id=":333_0_0" index="0" speed="12.00" length="0.10" width="3.40" shape="1297.94,936.10 1297.91,936.12"/>
        <lane id=":333_0_1" index="1" speed="12.00" length="0.10" width="3.40" shape="1296.33,933.10 1296.18,933.19"/>
    </edge>
    <edge id=":333_2" function="internal">
        <lane id=":333_2_0" index="0" speed="12.00" length="0.39" width="3.40" shape="1292.72,927.34 1293.12,927.11"/>
        <lane id=":333_2_1" index="1" speed="12.00" length="0.39" width="3.40" shape="1294.45,930.26 1294.73,930.11"/>
    </edge>
    <edge id=":339_0" function="internal">
        <lane id=":339_0_0" index="0" speed="6.45" length="11.30" width="3.40" shape="936.34,1094.63 933.26,1092.33 930.73,1091.54 928.74,1092.29 927.30,1094.55"/>
    </edge>
    <edge id=":339_1" function="internal">
        <lane id=":339_1_0" index="0" speed="9.03" length="26.35" width="3.40" shape="938.63,1092.12 933.47,1086.00 932.51,1080.93 935.74,1076.90 943.18,1073.92"/>
    </edge>
    <edge id=":339_2" function="internal">
        <lane id=":339_2_0" index="0" speed="5.70" length="9.55" width="3.40" shape="944.87,1080.51 942.18,1081.59 941.00,1083.05 941.35,1084.89 943.22,1087.11"/>
    </edge>
    <edge id=":339_3" function="internal">
        <lane id=":339_3_0" index="0" speed="12.00" length="23.38" width="3.40" shape="944.87,1080.51 938.72,1082.69 933.73,1085.75 929.93,1089.71 927.30,1094.55"/>
        <lane id=":339_3_1" index="1" speed="12.00" length="26.61" width="3.40" shape="944.03,1077.22 937.09,1079.69 931.46,1083.20 927.14,1087.74 924.13,1093.33"/>
    </edge>
    <edge id=":339_5" function="internal">
        <lane id=":339_5_0" index="0" speed="12.00" length="33.08" width="3.40" shape="917.78,1090.87 921.56,1083.81 926.91,1078.08 933.83,1073.69 942.33,1070.63"/>
        <lane id=":339_5_1" index="1" speed="12.00" length="29.85" width="3.40" shape="920.96,1092.10 924.35,1085.78 929.18,1080.64 935.46,1076.69 943.18,1073.92"/>
    </edge>
    <edge id=":339_7" function="internal">
        <lane id=":339_7_0" index="0" speed="9.40" length="7.86" width="3.40" shape="920.96,1092.10 924.43,1086.19 925.32,1085.72"/>
    </edge>
    <edge id=":339_8" function="internal">
        <lane id=":339_8_0" index="0" speed="9.40" length="17.70" width="3.40" shape="925.32,1085.72 928.91,1083.81 934.41,1084.95 940.93,1089.62"/>
    </edge>
    <edge id=":35_0" function="internal">
        <lane id=":35_0_0" index="0" speed="12.00" length="20.89" width="3.40" shape="1179.44,673.39 1174.17,676.34 1170.49,678.46 1167.05,680.92 1162.50,684.84"/>
        <lane id=":35_0_1" index="1" speed="12.00" length="20.89" width="3.40" shape="1177.75,670.44 1172.39,673.45 1168.51,675.73 1164.86,678.33 1160.21,682.32"/>
    </edge>
    <edge id=":35_2" function="internal">
        <lane id=":35_2_0" index="0" speed="9.05" length="6.11" width="3.40" shape="1177.75,670.44 1172.08,672.72"/>
    </edge>
    <edge id=":35_8" function="internal">
        <lane id=":35_8_0" index="0" speed="9.05" length="17.66" width="3.40" shape="1172.08,672.72 1171.31,673.02 1166.39,672.52 1162.98,668.93 1161.08,662.26"/>
    </edge>
    <edge id=":35_3" function="internal">
        <lane id=":35_3_0" index="0" speed="5.92" length="9.34" width="3.40" shape="1167.82,661.33 1168.57,663.95 1169.90,665.36 1171.84,665.56 1174.37,664.54"/>
    </edge>
    <edge id=":35_4" function="internal">
        <lane id=":35_4_0" index="0" speed="12.00" length="21.73" width="3.40" shape="1164.45,661.80 1164.96,668.64 1164.42,674.34 1162.84,678.90 1160.21,682.32"/>
    </edge>
    <edge id=":35_5" function="internal">
        <lane id=":35_5_0" index="0" speed="11.05" length="15.16" width="3.40" shape="1155.65,677.28 1157.14,675.14 1157.98,672.00 1158.17,667.86 1157.72,662.73"/>
    </edge>
    <edge id=":35_6" function="internal">
        <lane id=":35_6_0" index="0" speed="12.00" length="22.35" width="3.40" shape="1155.65,677.28 1160.48,673.16 1164.53,670.26 1168.83,667.69 1174.37,664.54"/>
        <lane id=":35_6_1" index="1" speed="12.00" length="22.35" width="3.40" shape="1157.93,679.80 1162.67,675.75 1166.52,672.99 1170.61,670.57 1176.06,667.49"/>
    </edge>
    <edge id=":356_0" function="internal">
        <lane id=":356_0_0" index="0" speed="10.49" length="17.36" width="3.40" shape="523.30,840.11 520.65,840.68 517.82,842.85 514.80,846.62 511.59,851.98"/>
    </edge>
    <edge id=":356_1" function="internal">
        <lane id=":356_1_0" index="0" speed="12.00" length="25.01" width="3.40" shape="523.30,840.11 516.66,839.79 511.02,840.06 505.40,840.75 498.79,841.70"/>
        <lane id=":356_1_1" index="1" speed="12.00" length="25.01" width="3.40" shape="523.60,836.72 516.84,836.41 510.94,836.68 505.05,837.38 498.33,838.33"/>
    </edge>
    <edge id=":356_3" function="internal">
        <lane id=":356_3_0" index="0" speed="12.00" length="26.55" width="3.40" shape="497.40,831.60 504.36,830.64 510.78,829.93 517.21,829.64 524.21,829.95"/>
        <lane id=":356_3_1" index="1" speed="12.00" length="26.55" width="3.40" shape="497.86,834.97 504.71,834.01 510.86,833.30 517.03,833.02 523.90,833.34"/>
    </edge>
    <edge id=":356_5" function="internal">
        <lane id=":356_5_0" index="0" speed="8.58" length="3.81" width="3.40" shape="497.86,834.97 501.67,835.25"/>
    </edge>
    <edge id=":356_8" function="internal">
        <lane id=":356_8_0" index="0" speed="8.58" length="20.51" width="3.40" shape="501.67,835.25 504.59,835.48 508.95,838.69 510.45,843.89 508.59,850.38"/>
    </edge>
    <edge id=":356_6" function="internal">
        <lane id=":356_6_0" index="0" speed="5.66" length="9.64" width="3.40" shape="502.60,847.17 503.66,844.40 503.38,842.57 501.76,841.67 498.79,841.70"/>
    </edge>
    <edge id=":356_7" function="internal">
        <lane id=":356_7_0" index="0" speed="12.00" length="25.22" width="3.40" shape="505.59,848.77 510.01,841.70 514.54,836.77 519.17,833.98 523.90,833.34"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="12.00" length="38.57" width="3.40" shape="712.63,685.34 712.85,675.13 716.17,666.87 722.59,660.57 732.11,656.23"/>
        <lane id=":4_0_1" index="1" speed="12.00" length="33.76" width="3.40" shape="716.01,684.94 716.21,676.01 719.12,668.80 724.75,663.29 733.09,659.48"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="8.56" length="6.79" width="3.40" shape="716.01,684.94 716.79,678.20"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" speed="8.56" length="18.05" width="3.40" shape="716.79,678.20 720.38,674.02 725.88,672.88 732.39,675.23"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="5.71" length="10.13" width="3.40" shape="728.76,680.98 725.80,679.54 723.82,679.59 722.80,681.12 722.76,684.14"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="8.46" length="24.59" width="3.40" shape="730.58,678.10 725.84,673.27 724.78,667.84 727.25,662.89 733.09,659.48"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="5.60" length="9.82" width="3.40" shape="735.07,665.99 732.25,667.23 731.16,668.70 731.82,670.41 734.21,672.35"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="11.04" length="24.15" width="3.40" shape="735.07,665.99 729.07,668.71 725.01,672.65 722.91,677.79 722.76,684.14"/>
        <lane id=":4_6_1" index="1" speed="12.00" length="28.95" width="3.40" shape="734.08,662.74 726.91,666.00 722.07,670.72 719.56,676.90 719.39,684.54"/>
    </edge>
    <edge id=":41_0" function="internal">
        <lane id=":41_0_0" index="0" speed="8.97" length="13.86" width="3.40" shape="1052.79,791.45 1051.24,787.03 1049.37,783.84 1047.21,781.89 1044.74,781.19"/>
    </edge>
    <edge id=":41_1" function="internal">
        <lane id=":41_1_0" index="0" speed="12.00" length="35.40" width="3.40" shape="1052.79,791.45 1051.77,783.21 1053.36,775.22 1057.57,767.48 1064.39,759.98"/>
        <lane id=":41_1_1" index="1" speed="12.00" length="31.63" width="3.40" shape="1056.07,790.54 1055.19,783.27 1056.67,776.17 1060.50,769.25 1066.67,762.50"/>
    </edge>
    <edge id=":41_3" function="internal">
        <lane id=":41_3_0" index="0" speed="9.56" length="26.91" width="3.40" shape="1056.07,790.54 1055.66,783.38 1058.77,778.93 1064.70,776.91 1072.75,777.05"/>
    </edge>
    <edge id=":41_4" function="internal">
        <lane id=":41_4_0" index="0" speed="6.80" length="12.90" width="3.40" shape="1071.90,783.80 1067.18,783.58 1064.06,784.33 1062.54,786.04 1062.62,788.72"/>
    </edge>
    <edge id=":41_5" function="internal">
        <lane id=":41_5_0" index="0" speed="12.00" length="27.45" width="3.40" shape="1071.90,783.80 1064.87,782.91 1058.34,782.14 1051.80,781.56 1044.74,781.19"/>
        <lane id=":41_5_1" index="1" speed="12.00" length="27.45" width="3.40" shape="1072.32,780.42 1065.25,779.53 1058.61,778.76 1051.96,778.16 1044.85,777.79"/>
    </edge>
    <edge id=":41_7" function="internal">
        <lane id=":41_7_0" index="0" speed="8.47" length="3.59" width="3.40" shape="1072.32,780.42 1068.96,779.17"/>
    </edge>
    <edge id=":41_16" function="internal">
        <lane id=":41_16_0" index="0" speed="8.47" length="21.00" width="3.40" shape="1068.96,779.17 1065.98,778.06 1062.71,773.60 1062.84,768.08 1066.67,762.50"/>
    </edge>
    <edge id=":41_8" function="internal">
        <lane id=":41_8_0" index="0" speed="5.61" length="9.81" width="3.40" shape="1071.24,767.54 1069.22,769.86 1068.87,771.66 1070.19,772.93 1073.17,773.68"/>
    </edge>
    <edge id=":41_9" function="internal">
        <lane id=":41_9_0" index="0" speed="12.00" length="24.09" width="3.40" shape="1071.24,767.54 1066.35,772.81 1063.29,778.09 1062.04,783.39 1062.62,788.72"/>
        <lane id=":41_9_1" index="1" speed="12.00" length="27.86" width="3.40" shape="1068.96,765.02 1063.43,771.03 1059.98,777.13 1058.62,783.33 1059.34,789.63"/>
    </edge>
    <edge id=":41_11" function="internal">
        <lane id=":41_11_0" index="0" speed="12.00" length="28.02" width="3.40" shape="1068.96,765.02 1063.47,769.90 1057.87,774.05 1051.79,776.88 1044.85,777.79"/>
    </edge>
    <edge id=":41_12" function="internal">
        <lane id=":41_12_0" index="0" speed="12.00" length="23.11" width="3.40" shape="1045.06,771.00 1051.26,770.35 1055.70,768.13 1059.65,764.58 1064.39,759.98"/>
    </edge>
    <edge id=":41_13" function="internal">
        <lane id=":41_13_0" index="0" speed="12.00" length="28.09" width="3.40" shape="1045.06,771.00 1052.28,771.37 1059.15,771.99 1066.00,772.77 1073.17,773.68"/>
        <lane id=":41_13_1" index="1" speed="12.00" length="28.09" width="3.40" shape="1044.96,774.39 1052.12,774.77 1058.88,775.37 1065.63,776.15 1072.75,777.05"/>
    </edge>
    <edge id=":41_15" function="internal">
        <lane id=":41_15_0" index="0" speed="11.30" length="4.70" width="3.40" shape="1044.96,774.39 1049.54,775.43"/>
    </edge>
    <edge id=":41_17" function="internal">
        <lane id=":41_17_0" index="0" speed="11.30" length="17.78" width="3.40" shape="1049.54,775.43 1049.69,775.47 1053.67,778.37 1056.89,783.09 1059.34,789.63"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" speed="5.88" length="9.36" width="3.40" shape="1150.68,199.71 1149.13,197.45 1147.42,196.55 1145.54,197.03 1143.51,198.88"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" speed="12.00" length="33.91" width="3.40" shape="1150.68,199.71 1134.26,170.19"/>
        <lane id=":45_1_1" index="1" speed="12.00" length="33.91" width="3.40" shape="1153.73,198.19 1137.17,168.45"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" speed="12.00" length="4.18" width="3.40" shape="1153.73,198.19 1152.44,194.21"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" speed="9.74" length="4.19" width="3.40" shape="1153.73,198.19 1152.44,194.20"/>
    </edge>
    <edge id=":45_25" function="internal">
        <lane id=":45_25_0" index="0" speed="12.00" length="29.58" width="3.40" shape="1152.44,194.21 1151.27,190.59 1150.43,181.86 1150.93,173.01 1152.51,165.02"/>
    </edge>
    <edge id=":45_26" function="internal">
        <lane id=":45_26_0" index="0" speed="9.74" length="21.33" width="3.40" shape="1152.44,194.20 1151.55,191.46 1152.44,186.13 1156.39,182.18 1163.40,179.63"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" speed="6.97" length="12.44" width="3.40" shape="1164.84,186.27 1161.33,187.52 1159.31,189.42 1158.81,191.97 1159.81,195.16"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" speed="12.00" length="25.34" width="3.40" shape="1164.84,186.27 1158.29,188.06 1152.91,190.49 1148.17,193.97 1143.51,198.88"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" speed="12.00" length="37.11" width="3.40" shape="1164.84,186.27 1155.99,186.78 1147.94,184.27 1140.69,178.74 1134.26,170.19"/>
        <lane id=":45_7_1" index="1" speed="12.00" length="32.86" width="3.40" shape="1164.12,182.95 1156.38,183.36 1149.31,181.08 1142.91,176.11 1137.17,168.45"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" speed="9.37" length="27.13" width="3.40" shape="1164.12,182.95 1156.96,182.82 1152.77,179.22 1151.34,173.00 1152.51,165.02"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" speed="6.63" length="12.84" width="3.40" shape="1159.06,166.85 1158.14,171.53 1158.44,174.67 1159.95,176.26 1162.67,176.31"/>
    </edge>
    <edge id=":45_11" function="internal">
        <lane id=":45_11_0" index="0" speed="12.00" length="28.96" width="3.40" shape="1159.06,166.85 1157.41,174.08 1156.75,181.26 1157.43,188.32 1159.81,195.16"/>
    </edge>
    <edge id=":45_12" function="internal">
        <lane id=":45_12_0" index="0" speed="12.00" length="35.07" width="3.40" shape="1159.06,166.85 1156.39,174.84 1152.67,183.60 1148.26,191.99 1143.51,198.88"/>
        <lane id=":45_12_1" index="1" speed="12.00" length="35.07" width="3.40" shape="1155.78,165.94 1153.22,173.73 1149.73,182.05 1145.54,190.01 1140.90,196.70"/>
    </edge>
    <edge id=":45_14" function="internal">
        <lane id=":45_14_0" index="0" speed="8.39" length="24.72" width="3.40" shape="1155.78,165.94 1152.44,171.83 1147.44,174.31 1141.95,173.24 1137.17,168.45"/>
    </edge>
    <edge id=":45_15" function="internal">
        <lane id=":45_15_0" index="0" speed="5.58" length="9.95" width="3.40" shape="1143.00,164.95 1144.92,167.45 1146.60,168.14 1148.04,167.03 1149.23,164.11"/>
    </edge>
    <edge id=":45_16" function="internal">
        <lane id=":45_16_0" index="0" speed="11.87" length="24.35" width="3.40" shape="1143.00,164.95 1147.34,170.84 1152.07,174.70 1157.18,176.52 1162.67,176.31"/>
    </edge>
    <edge id=":45_17" function="internal">
        <lane id=":45_17_0" index="0" speed="12.00" length="34.44" width="3.40" shape="1143.00,164.95 1159.81,195.16"/>
        <lane id=":45_17_1" index="1" speed="12.00" length="34.44" width="3.40" shape="1140.09,166.70 1156.77,196.68"/>
    </edge>
    <edge id=":45_19" function="internal">
        <lane id=":45_19_0" index="0" speed="12.00" length="10.07" width="3.40" shape="1140.09,166.70 1144.19,175.32 1144.29,175.83"/>
    </edge>
    <edge id=":45_27" function="internal">
        <lane id=":45_27_0" index="0" speed="12.00" length="22.09" width="3.40" shape="1144.29,175.83 1145.69,183.20 1144.59,190.33 1140.90,196.70"/>
    </edge>
    <edge id=":45_20" function="internal">
        <lane id=":45_20_0" index="0" speed="11.78" length="23.72" width="3.40" shape="1135.67,192.35 1138.17,187.86 1138.77,182.67 1137.46,176.78 1134.26,170.19"/>
    </edge>
    <edge id=":45_21" function="internal">
        <lane id=":45_21_0" index="0" speed="12.00" length="32.24" width="3.40" shape="1135.67,192.35 1140.11,186.05 1143.84,178.96 1146.88,171.50 1149.23,164.11"/>
        <lane id=":45_21_1" index="1" speed="12.00" length="32.24" width="3.40" shape="1138.28,194.53 1142.83,188.03 1146.79,180.50 1150.05,172.61 1152.51,165.02"/>
    </edge>
    <edge id=":45_23" function="internal">
        <lane id=":45_23_0" index="0" speed="12.00" length="29.71" width="3.40" shape="1138.28,194.53 1143.53,189.26 1149.58,184.99 1156.25,181.77 1163.40,179.63"/>
    </edge>
    <edge id=":45_24" function="internal">
        <lane id=":45_24_0" index="0" speed="9.04" length="24.13" width="3.40" shape="1138.28,194.53 1143.52,189.76 1148.35,188.53 1152.76,190.83 1156.77,196.68"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" speed="12.00" length="38.80" width="3.40" shape="1312.42,130.71 1320.41,137.94 1324.76,145.96 1325.47,154.78 1322.54,164.39"/>
        <lane id=":47_0_1" index="1" speed="12.00" length="33.95" width="3.40" shape="1310.48,133.50 1317.51,139.85 1321.36,146.87 1322.01,154.56 1319.47,162.93"/>
    </edge>
    <edge id=":47_2" function="internal">
        <lane id=":47_2_0" index="0" speed="8.41" length="6.53" width="3.40" shape="1310.48,133.50 1314.79,138.40"/>
    </edge>
    <edge id=":47_8" function="internal">
        <lane id=":47_8_0" index="0" speed="8.41" length="18.17" width="3.40" shape="1314.79,138.40 1314.95,138.58 1315.67,144.11 1312.88,148.94 1306.80,151.92"/>
    </edge>
    <edge id=":47_3" function="internal">
        <lane id=":47_3_0" index="0" speed="5.59" length="9.92" width="3.40" shape="1305.35,145.27 1308.33,144.26 1309.52,142.88 1308.94,141.16 1306.59,139.08"/>
    </edge>
    <edge id=":47_4" function="internal">
        <lane id=":47_4_0" index="0" speed="8.72" length="25.51" width="3.40" shape="1306.08,148.59 1313.32,148.47 1318.52,151.20 1320.85,156.21 1319.47,162.93"/>
    </edge>
    <edge id=":47_5" function="internal">
        <lane id=":47_5_0" index="0" speed="5.93" length="10.89" width="3.40" shape="1313.33,160.02 1314.17,157.19 1313.48,155.45 1311.26,154.80 1307.52,155.24"/>
    </edge>
    <edge id=":47_6" function="internal">
        <lane id=":47_6_0" index="0" speed="11.01" length="24.25" width="3.40" shape="1313.33,160.02 1315.08,154.13 1314.54,148.68 1311.71,143.66 1306.59,139.08"/>
        <lane id=":47_6_1" index="1" speed="12.00" length="29.10" width="3.40" shape="1316.40,161.48 1318.55,154.35 1317.95,147.77 1314.61,141.75 1308.53,136.29"/>
    </edge>
    <edge id=":472_0" function="internal">
        <lane id=":472_0_0" index="0" speed="12.00" length="24.21" width="3.40" shape="371.64,870.80 356.18,852.13"/>
        <lane id=":472_0_1" index="1" speed="12.00" length="24.21" width="3.40" shape="374.25,868.61 358.83,849.99"/>
    </edge>
    <edge id=":472_2" function="internal">
        <lane id=":472_2_0" index="0" speed="9.02" length="6.53" width="3.40" shape="374.25,868.61 370.73,863.11"/>
    </edge>
    <edge id=":472_8" function="internal">
        <lane id=":472_8_0" index="0" speed="9.02" length="19.56" width="3.40" shape="370.73,863.11 370.00,861.95 369.71,856.82 373.37,853.21 380.99,851.12"/>
    </edge>
    <edge id=":472_3" function="internal">
        <lane id=":472_3_0" index="0" speed="5.72" length="9.53" width="3.40" shape="381.92,857.86 379.13,858.62 377.80,859.94 377.90,861.81 379.45,864.24"/>
    </edge>
    <edge id=":472_4" function="internal">
        <lane id=":472_4_0" index="0" speed="12.00" length="23.97" width="3.40" shape="381.45,854.49 373.63,855.09 367.25,854.55 362.31,852.85 358.83,849.99"/>
    </edge>
    <edge id=":472_5" function="internal">
        <lane id=":472_5_0" index="0" speed="11.26" length="17.04" width="3.40" shape="364.12,845.73 366.31,847.30 369.78,848.16 374.51,848.31 380.52,847.75"/>
    </edge>
    <edge id=":472_6" function="internal">
        <lane id=":472_6_0" index="0" speed="12.00" length="24.08" width="3.40" shape="364.12,845.73 379.45,864.24"/>
        <lane id=":472_6_1" index="1" speed="12.00" length="24.08" width="3.40" shape="361.47,847.86 376.85,866.43"/>
    </edge>
    <edge id=":488_0" function="internal">
        <lane id=":488_0_0" index="0" speed="12.00" length="35.53" width="3.40" shape="461.09,946.26 456.14,952.85 449.44,957.48 440.96,960.13 430.73,960.82"/>
        <lane id=":488_0_1" index="1" speed="12.00" length="31.76" width="3.40" shape="458.09,944.65 453.71,950.44 447.71,954.50 440.08,956.83 430.82,957.42"/>
    </edge>
    <edge id=":488_2" function="internal">
        <lane id=":488_2_0" index="0" speed="9.67" length="7.64" width="3.40" shape="458.09,944.65 453.38,950.15 452.99,950.23"/>
    </edge>
    <edge id=":488_8" function="internal">
        <lane id=":488_8_0" index="0" speed="9.67" length="19.64" width="3.40" shape="452.99,950.23 448.01,951.15 442.25,948.41 436.38,942.69"/>
    </edge>
    <edge id=":488_3" function="internal">
        <lane id=":488_3_0" index="0" speed="6.93" length="13.30" width="3.40" shape="441.59,938.32 445.03,941.84 447.93,943.53 450.29,943.40 452.10,941.44"/>
    </edge>
    <edge id=":488_4" function="internal">
        <lane id=":488_4_0" index="0" speed="8.44" length="24.63" width="3.40" shape="438.98,940.51 442.00,946.56 441.33,952.07 437.44,956.02 430.82,957.42"/>
    </edge>
    <edge id=":488_5" function="internal">
        <lane id=":488_5_0" index="0" speed="5.60" length="9.85" width="3.40" shape="431.00,950.63 434.09,950.34 435.58,949.29 435.47,947.47 433.77,944.88"/>
    </edge>
    <edge id=":488_6" function="internal">
        <lane id=":488_6_0" index="0" speed="12.00" length="24.23" width="3.40" shape="431.00,950.63 438.30,950.21 444.25,948.54 448.85,945.62 452.10,941.44"/>
        <lane id=":488_6_1" index="1" speed="12.00" length="28.00" width="3.40" shape="430.91,954.02 439.19,953.52 445.98,951.52 451.28,948.03 455.09,943.05"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" speed="4.03" length="2.53" width="3.40" shape="1348.71,359.20 1348.57,358.54 1348.25,358.05 1347.76,357.74 1347.09,357.62"/>
        <lane id=":49_0_1" index="1" speed="6.28" length="7.58" width="3.40" shape="1352.10,358.97 1351.68,356.97 1350.73,355.51 1349.25,354.60 1347.24,354.22"/>
    </edge>
    <edge id=":49_2" function="internal">
        <lane id=":49_2_0" index="0" speed="9.27" length="17.68" width="3.40" shape="1347.54,347.43 1352.23,348.30 1355.69,350.43 1357.91,353.84 1358.89,358.51"/>
        <lane id=":49_2_1" index="1" speed="7.92" length="12.63" width="3.40" shape="1347.39,350.83 1350.74,351.45 1353.21,352.97 1354.79,355.40 1355.49,358.74"/>
    </edge>
    <edge id=":492_0" function="internal">
        <lane id=":492_0_0" index="0" speed="12.00" length="19.37" width="3.40" shape="584.73,1220.26 581.79,1215.48 579.54,1212.35 576.95,1209.49 573.00,1205.48"/>
        <lane id=":492_0_1" index="1" speed="12.00" length="19.37" width="3.40" shape="587.65,1218.53 584.59,1213.53 582.24,1210.27 579.54,1207.28 575.43,1203.10"/>
    </edge>
    <edge id=":492_2" function="internal">
        <lane id=":492_2_0" index="0" speed="10.60" length="4.67" width="3.40" shape="587.65,1218.53 585.92,1214.19"/>
    </edge>
    <edge id=":492_8" function="internal">
        <lane id=":492_8_0" index="0" speed="10.60" length="15.12" width="3.40" shape="585.92,1214.19 585.88,1214.08 585.80,1209.59 587.43,1205.04 590.76,1200.44"/>
    </edge>
    <edge id=":492_3" function="internal">
        <lane id=":492_3_0" index="0" speed="8.06" length="11.08" width="3.40" shape="595.81,1205.00 593.79,1207.71 592.73,1210.28 592.63,1212.73 593.50,1215.05"/>
    </edge>
    <edge id=":492_4" function="internal">
        <lane id=":492_4_0" index="0" speed="9.36" length="20.65" width="3.40" shape="593.28,1202.72 588.89,1206.37 584.46,1207.65 579.97,1206.56 575.43,1203.10"/>
    </edge>
    <edge id=":492_5" function="internal">
        <lane id=":492_5_0" index="0" speed="6.46" length="9.21" width="3.40" shape="580.28,1198.33 582.30,1199.87 584.30,1200.36 586.28,1199.79 588.24,1198.16"/>
    </edge>
    <edge id=":492_6" function="internal">
        <lane id=":492_6_0" index="0" speed="12.00" length="20.99" width="3.40" shape="580.28,1198.33 584.58,1202.74 587.60,1206.14 590.26,1209.81 593.50,1215.05"/>
        <lane id=":492_6_1" index="1" speed="12.00" length="20.99" width="3.40" shape="577.85,1200.71 582.08,1205.03 584.93,1208.20 587.42,1211.65 590.57,1216.79"/>
    </edge>
    <edge id=":507_0" function="internal">
        <lane id=":507_0_0" index="0" speed="12.00" length="27.96" width="3.40" shape="1042.05,1177.90 1035.14,1180.00 1028.34,1181.34 1021.44,1182.24 1014.21,1182.99"/>
        <lane id=":507_0_1" index="1" speed="12.00" length="27.96" width="3.40" shape="1040.88,1174.71 1034.10,1176.78 1027.58,1178.06 1020.95,1178.89 1013.86,1179.61"/>
    </edge>
    <edge id=":507_2" function="internal">
        <lane id=":507_2_0" index="0" speed="12.00" length="4.41" width="3.40" shape="1040.88,1174.71 1036.50,1175.21"/>
    </edge>
    <edge id=":507_8" function="internal">
        <lane id=":507_8_0" index="0" speed="12.00" length="22.33" width="3.40" shape="1036.50,1175.21 1036.19,1175.24 1030.72,1173.68 1024.46,1170.02 1017.43,1164.28"/>
    </edge>
    <edge id=":507_3" function="internal">
        <lane id=":507_3_0" index="0" speed="11.54" length="19.42" width="3.40" shape="1022.02,1159.26 1027.48,1163.88 1032.05,1166.92 1035.74,1168.41 1038.54,1168.32"/>
    </edge>
    <edge id=":507_4" function="internal">
        <lane id=":507_4_0" index="0" speed="8.44" length="24.63" width="3.40" shape="1019.73,1161.77 1023.52,1167.38 1023.57,1172.92 1020.23,1177.35 1013.86,1179.61"/>
    </edge>
    <edge id=":507_5" function="internal">
        <lane id=":507_5_0" index="0" speed="5.60" length="9.85" width="3.40" shape="1013.14,1172.85 1016.16,1172.16 1017.50,1170.92 1017.16,1169.13 1015.14,1166.78"/>
    </edge>
    <edge id=":507_6" function="internal">
        <lane id=":507_6_0" index="0" speed="12.00" length="26.30" width="3.40" shape="1013.14,1172.85 1019.98,1172.18 1026.05,1171.48 1032.01,1170.34 1038.54,1168.32"/>
        <lane id=":507_6_1" index="1" speed="12.00" length="26.30" width="3.40" shape="1013.50,1176.23 1020.47,1175.53 1026.81,1174.77 1033.05,1173.56 1039.71,1171.52"/>
    </edge>
    <edge id=":509_0" function="internal">
        <lane id=":509_0_0" index="0" speed="8.75" length="14.24" width="3.40" shape="899.91,1195.09 895.06,1195.93 891.51,1197.30 889.26,1199.18 888.30,1201.58"/>
    </edge>
    <edge id=":509_1" function="internal">
        <lane id=":509_1_0" index="0" speed="9.02" length="24.88" width="3.40" shape="899.55,1191.71 892.16,1191.49 887.80,1188.95 886.48,1184.08 888.19,1176.88"/>
    </edge>
    <edge id=":509_2" function="internal">
        <lane id=":509_2_0" index="0" speed="5.81" length="9.42" width="3.40" shape="894.53,1179.34 893.88,1182.06 894.39,1183.90 896.03,1184.87 898.83,1184.95"/>
    </edge>
    <edge id=":509_3" function="internal">
        <lane id=":509_3_0" index="0" speed="12.00" length="23.62" width="3.40" shape="894.53,1179.34 892.20,1185.35 890.50,1190.23 889.25,1195.23 888.30,1201.58"/>
        <lane id=":509_3_1" index="1" speed="12.00" length="23.62" width="3.40" shape="891.36,1178.11 889.00,1184.25 887.22,1189.42 885.91,1194.71 884.92,1201.19"/>
    </edge>
    <edge id=":509_5" function="internal">
        <lane id=":509_5_0" index="0" speed="12.00" length="25.34" width="3.40" shape="878.17,1200.41 879.22,1193.66 880.67,1187.81 882.59,1182.06 885.02,1175.66"/>
        <lane id=":509_5_1" index="1" speed="12.00" length="25.34" width="3.40" shape="881.55,1200.80 882.56,1194.18 883.95,1188.62 885.79,1183.16 888.19,1176.88"/>
    </edge>
    <edge id=":509_7" function="internal">
        <lane id=":509_7_0" index="0" speed="11.10" length="4.88" width="3.40" shape="881.55,1200.80 883.06,1196.17"/>
    </edge>
    <edge id=":509_8" function="internal">
        <lane id=":509_8_0" index="0" speed="11.10" length="18.56" width="3.40" shape="883.06,1196.17 883.12,1196.00 886.58,1192.32 891.94,1189.76 899.19,1188.33"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" speed="8.83" length="12.75" width="3.40" shape="1092.16,929.51 1090.76,927.41 1088.45,925.94 1085.22,925.09 1081.08,924.88"/>
    </edge>
    <edge id=":54_1" function="internal">
        <lane id=":54_1_0" index="0" speed="12.00" length="24.70" width="3.40" shape="1092.16,929.51 1089.82,923.24 1088.03,917.79 1086.42,912.28 1084.62,905.82"/>
        <lane id=":54_1_1" index="1" speed="12.00" length="24.70" width="3.40" shape="1095.33,928.28 1093.01,922.05 1091.25,916.71 1089.68,911.32 1087.90,904.91"/>
    </edge>
    <edge id=":54_3" function="internal">
        <lane id=":54_3_0" index="0" speed="12.00" length="4.45" width="3.40" shape="1095.33,928.28 1094.56,923.89"/>
    </edge>
    <edge id=":54_16" function="internal">
        <lane id=":54_16_0" index="0" speed="12.00" length="19.38" width="3.40" shape="1094.56,923.89 1094.50,923.52 1095.60,918.43 1098.63,913.02 1103.59,907.28"/>
    </edge>
    <edge id=":54_4" function="internal">
        <lane id=":54_4_0" index="0" speed="10.13" length="15.98" width="3.40" shape="1108.39,912.09 1104.71,916.20 1102.36,919.85 1101.34,923.05 1101.66,925.80"/>
    </edge>
    <edge id=":54_5" function="internal">
        <lane id=":54_5_0" index="0" speed="12.00" length="29.57" width="3.40" shape="1108.39,912.09 1102.54,917.04 1095.83,921.05 1088.57,923.78 1081.08,924.88"/>
        <lane id=":54_5_1" index="1" speed="12.00" length="29.57" width="3.40" shape="1105.99,909.68 1100.51,914.47 1094.59,918.15 1088.13,920.54 1081.01,921.48"/>
    </edge>
    <edge id=":54_7" function="internal">
        <lane id=":54_7_0" index="0" speed="9.02" length="25.39" width="3.40" shape="1105.99,909.68 1099.94,914.29 1094.91,915.03 1090.89,911.91 1087.90,904.91"/>
    </edge>
    <edge id=":54_8" function="internal">
        <lane id=":54_8_0" index="0" speed="5.77" length="9.46" width="3.40" shape="1094.45,903.09 1095.56,905.70 1097.06,906.86 1098.94,906.58 1101.19,904.87"/>
    </edge>
    <edge id=":54_9" function="internal">
        <lane id=":54_9_0" index="0" speed="12.00" length="24.01" width="3.40" shape="1094.45,903.09 1096.19,909.39 1097.69,914.56 1099.37,919.68 1101.66,925.80"/>
        <lane id=":54_9_1" index="1" speed="12.00" length="24.01" width="3.40" shape="1091.17,904.00 1092.94,910.35 1094.47,915.64 1096.19,920.86 1098.49,927.04"/>
    </edge>
    <edge id=":54_11" function="internal">
        <lane id=":54_11_0" index="0" speed="9.56" length="6.81" width="3.40" shape="1091.17,904.00 1092.21,910.73"/>
    </edge>
    <edge id=":54_17" function="internal">
        <lane id=":54_17_0" index="0" speed="9.56" length="17.77" width="3.40" shape="1092.21,910.73 1092.33,911.53 1091.02,916.95 1087.24,920.27 1081.01,921.48"/>
    </edge>
    <edge id=":54_12" function="internal">
        <lane id=":54_12_0" index="0" speed="6.73" length="11.53" width="3.40" shape="1080.86,914.68 1083.42,914.08 1084.90,912.40 1085.30,909.65 1084.62,905.82"/>
    </edge>
    <edge id=":54_13" function="internal">
        <lane id=":54_13_0" index="0" speed="12.00" length="24.60" width="3.40" shape="1080.86,914.68 1087.26,914.05 1092.12,912.34 1096.43,909.35 1101.19,904.87"/>
        <lane id=":54_13_1" index="1" speed="12.00" length="24.60" width="3.40" shape="1080.93,918.08 1087.70,917.29 1093.36,915.25 1098.47,911.91 1103.59,907.28"/>
    </edge>
    <edge id=":54_15" function="internal">
        <lane id=":54_15_0" index="0" speed="11.21" length="21.05" width="3.40" shape="1080.93,918.08 1087.26,918.53 1092.29,920.17 1096.04,923.01 1098.49,927.04"/>
    </edge>
    <edge id=":56_0" function="internal">
        <lane id=":56_0_0" index="0" speed="12.00" length="21.23" width="3.40" shape="1223.71,799.86 1218.22,802.36 1214.79,805.13 1211.80,808.60 1207.62,813.19"/>
        <lane id=":56_0_1" index="1" speed="12.00" length="22.68" width="3.40" shape="1222.57,796.66 1216.88,799.28 1213.02,802.33 1209.60,806.07 1205.22,810.78"/>
    </edge>
    <edge id=":56_2" function="internal">
        <lane id=":56_2_0" index="0" speed="12.00" length="24.17" width="3.40" shape="1222.57,796.66 1216.27,798.20 1210.84,798.24 1205.31,797.42 1198.73,796.38"/>
    </edge>
    <edge id=":56_3" function="internal">
        <lane id=":56_3_0" index="0" speed="12.00" length="21.87" width="3.40" shape="1199.58,789.63 1205.68,790.72 1210.12,791.66 1214.48,791.74 1220.30,790.25"/>
        <lane id=":56_3_1" index="1" speed="12.00" length="21.87" width="3.40" shape="1199.15,793.00 1205.49,794.07 1210.48,794.95 1215.37,794.97 1221.43,793.45"/>
    </edge>
    <edge id=":56_5" function="internal">
        <lane id=":56_5_0" index="0" speed="8.54" length="24.43" width="3.40" shape="1199.15,793.00 1205.51,795.30 1208.84,799.62 1208.85,805.08 1205.22,810.78"/>
    </edge>
    <edge id=":56_6" function="internal">
        <lane id=":56_6_0" index="0" speed="5.64" length="9.70" width="3.40" shape="1200.42,805.96 1202.28,803.60 1202.54,801.77 1201.22,800.49 1198.30,799.75"/>
    </edge>
    <edge id=":56_7" function="internal">
        <lane id=":56_7_0" index="0" speed="12.00" length="24.88" width="3.40" shape="1200.42,805.96 1205.19,801.00 1209.48,796.71 1214.21,793.12 1220.30,790.25"/>
        <lane id=":56_7_1" index="1" speed="12.00" length="24.88" width="3.40" shape="1202.82,808.37 1207.39,803.53 1211.25,799.52 1215.55,796.20 1221.43,793.45"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="6.10" length="10.11" width="3.40" shape="1134.05,491.78 1133.24,488.70 1131.86,486.98 1129.90,486.62 1127.37,487.61"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="12.00" length="29.48" width="3.40" shape="1134.05,491.78 1133.65,484.15 1134.56,476.42 1136.82,469.03 1140.50,462.41"/>
        <lane id=":6_1_1" index="1" speed="12.00" length="29.48" width="3.40" shape="1137.41,491.32 1136.92,484.07 1137.62,477.18 1139.67,470.64 1143.25,464.41"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="9.02" length="25.04" width="3.40" shape="1137.41,491.32 1137.39,483.86 1139.81,479.41 1144.66,477.98 1151.95,479.57"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="5.79" length="9.43" width="3.40" shape="1149.63,485.96 1146.88,485.36 1145.05,485.90 1144.14,487.57 1144.15,490.38"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="12.00" length="23.08" width="3.40" shape="1149.63,485.96 1143.70,484.41 1138.01,484.17 1132.57,485.24 1127.37,487.61"/>
        <lane id=":6_5_1" index="1" speed="12.00" length="26.10" width="3.40" shape="1150.79,482.76 1144.11,481.03 1137.69,480.77 1131.53,481.99 1125.63,484.69"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" speed="9.44" length="24.37" width="3.40" shape="1150.79,482.76 1144.14,479.37 1140.66,475.18 1140.37,470.19 1143.25,464.41"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" speed="6.55" length="11.04" width="3.40" shape="1148.76,468.39 1147.66,470.79 1148.02,472.92 1149.83,474.78 1153.11,476.37"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" speed="12.00" length="24.62" width="3.40" shape="1148.76,468.39 1144.85,473.93 1142.06,478.95 1140.63,484.30 1140.78,490.85"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" speed="12.00" length="28.28" width="3.40" shape="1148.76,468.39 1144.15,474.09 1139.09,479.12 1133.51,483.59 1127.37,487.61"/>
        <lane id=":6_10_1" index="1" speed="12.00" length="28.28" width="3.40" shape="1146.01,466.40 1141.56,471.96 1136.84,476.67 1131.61,480.82 1125.63,484.69"/>
    </edge>
    <edge id=":6_12" function="internal">
        <lane id=":6_12_0" index="0" speed="12.00" length="25.54" width="3.40" shape="1122.15,478.85 1127.81,475.26 1132.35,471.75 1136.37,467.68 1140.50,462.41"/>
        <lane id=":6_12_1" index="1" speed="12.00" length="25.54" width="3.40" shape="1123.89,481.77 1129.71,478.04 1134.59,474.21 1138.96,469.82 1143.25,464.41"/>
    </edge>
    <edge id=":6_14" function="internal">
        <lane id=":6_14_0" index="0" speed="12.00" length="5.58" width="3.40" shape="1123.89,481.77 1128.95,479.45"/>
    </edge>
    <edge id=":6_15" function="internal">
        <lane id=":6_15_0" index="0" speed="9.18" length="4.41" width="3.40" shape="1123.89,481.77 1127.97,480.10"/>
    </edge>
    <edge id=":6_16" function="internal">
        <lane id=":6_16_0" index="0" speed="12.00" length="23.54" width="3.40" shape="1128.95,479.45 1130.49,478.75 1137.37,477.37 1144.52,477.64 1151.95,479.57"/>
    </edge>
    <edge id=":6_17" function="internal">
        <lane id=":6_17_0" index="0" speed="9.18" length="20.29" width="3.40" shape="1127.97,480.10 1130.36,479.11 1135.33,479.74 1138.81,483.65 1140.78,490.85"/>
    </edge>
    <edge id=":614_0" function="internal">
        <lane id=":614_0_0" index="0" speed="5.58" length="9.95" width="3.40" shape="217.33,970.09 216.88,966.96 215.76,965.53 213.96,965.80 211.49,967.76"/>
    </edge>
    <edge id=":614_1" function="internal">
        <lane id=":614_1_0" index="0" speed="12.00" length="29.60" width="3.40" shape="217.33,970.09 216.43,961.90 214.23,954.78 210.72,948.74 205.89,943.77"/>
    </edge>
    <edge id=":614_2" function="internal">
        <lane id=":614_2_0" index="0" speed="12.00" length="36.65" width="3.40" shape="217.33,970.09 217.26,961.51 217.46,951.64 217.91,941.79 218.61,933.24"/>
        <lane id=":614_2_1" index="1" speed="12.00" length="36.65" width="3.40" shape="220.72,969.99 220.65,961.49 220.85,951.78 221.29,942.09 221.99,933.61"/>
    </edge>
    <edge id=":614_4" function="internal">
        <lane id=":614_4_0" index="0" speed="10.84" length="9.92" width="3.40" shape="220.72,969.99 221.29,960.57 221.44,960.12"/>
    </edge>
    <edge id=":614_25" function="internal">
        <lane id=":614_25_0" index="0" speed="10.84" length="18.06" width="3.40" shape="221.44,960.12 223.58,953.88 227.59,949.95 233.31,948.75"/>
    </edge>
    <edge id=":614_5" function="internal">
        <lane id=":614_5_0" index="0" speed="8.52" length="16.83" width="3.40" shape="233.13,955.55 230.53,956.38 228.73,959.03 227.73,963.51 227.52,969.81"/>
    </edge>
    <edge id=":614_6" function="internal">
        <lane id=":614_6_0" index="0" speed="12.00" length="25.44" width="3.40" shape="233.13,955.55 228.33,956.22 223.13,958.48 217.51,962.32 211.49,967.76"/>
    </edge>
    <edge id=":614_7" function="internal">
        <lane id=":614_7_0" index="0" speed="12.00" length="29.10" width="3.40" shape="233.13,955.55 225.75,954.48 218.68,951.92 212.02,948.23 205.89,943.77"/>
        <lane id=":614_7_1" index="1" speed="12.00" length="29.10" width="3.40" shape="233.22,952.15 226.16,951.20 219.79,948.90 213.84,945.46 208.03,941.13"/>
    </edge>
    <edge id=":614_9" function="internal">
        <lane id=":614_9_0" index="0" speed="10.17" length="24.98" width="3.40" shape="233.22,952.15 227.56,950.86 223.80,947.34 221.94,941.59 221.99,933.61"/>
    </edge>
    <edge id=":614_10" function="internal">
        <lane id=":614_10_0" index="0" speed="7.61" length="13.46" width="3.40" shape="228.75,934.36 228.60,939.11 229.32,942.52 230.92,944.61 233.40,945.35"/>
    </edge>
    <edge id=":614_11" function="internal">
        <lane id=":614_11_0" index="0" speed="12.00" length="35.72" width="3.40" shape="228.75,934.36 228.06,942.68 227.62,952.06 227.45,961.45 227.52,969.81"/>
        <lane id=":614_11_1" index="1" speed="12.00" length="35.72" width="3.40" shape="225.37,933.99 224.68,942.38 224.24,951.92 224.05,961.47 224.12,969.90"/>
    </edge>
    <edge id=":614_13" function="internal">
        <lane id=":614_13_0" index="0" speed="12.00" length="5.05" width="3.40" shape="225.37,933.99 224.16,938.88"/>
    </edge>
    <edge id=":614_14" function="internal">
        <lane id=":614_14_0" index="0" speed="9.02" length="5.18" width="3.40" shape="225.37,933.99 224.15,939.02"/>
    </edge>
    <edge id=":614_26" function="internal">
        <lane id=":614_26_0" index="0" speed="12.00" length="30.76" width="3.40" shape="224.16,938.88 223.36,942.09 219.47,950.75 214.46,958.87 209.08,965.36"/>
    </edge>
    <edge id=":614_27" function="internal">
        <lane id=":614_27_0" index="0" speed="9.02" length="21.05" width="3.40" shape="224.15,939.02 223.49,941.72 219.97,945.49 214.82,945.29 208.03,941.13"/>
    </edge>
    <edge id=":614_15" function="internal">
        <lane id=":614_15_0" index="0" speed="5.71" length="9.54" width="3.40" shape="212.31,935.84 214.77,937.35 216.65,937.43 217.93,936.06 218.61,933.24"/>
    </edge>
    <edge id=":614_16" function="internal">
        <lane id=":614_16_0" index="0" speed="12.00" length="23.73" width="3.40" shape="212.31,935.84 217.48,939.94 222.02,942.85 226.98,944.64 233.40,945.35"/>
    </edge>
    <edge id=":614_17" function="internal">
        <lane id=":614_17_0" index="0" speed="12.00" length="38.41" width="3.40" shape="212.31,935.84 218.74,942.39 223.42,950.24 226.34,959.38 227.52,969.81"/>
        <lane id=":614_17_1" index="1" speed="12.00" length="35.47" width="3.40" shape="210.17,938.48 216.06,944.51 220.35,951.75 223.04,960.22 224.12,969.90"/>
    </edge>
    <edge id=":614_19" function="internal">
        <lane id=":614_19_0" index="0" speed="11.42" length="32.32" width="3.40" shape="210.17,938.48 216.39,945.16 217.94,951.48 215.34,958.02 209.08,965.36"/>
    </edge>
    <edge id=":614_20" function="internal">
        <lane id=":614_20_0" index="0" speed="8.99" length="19.58" width="3.40" shape="204.27,960.55 208.12,955.75 209.68,951.35 208.93,947.36 205.89,943.77"/>
    </edge>
    <edge id=":614_21" function="internal">
        <lane id=":614_21_0" index="0" speed="12.00" length="32.47" width="3.40" shape="204.27,960.55 209.34,954.70 213.68,947.97 216.91,940.71 218.61,933.24"/>
        <lane id=":614_21_1" index="1" speed="12.00" length="32.47" width="3.40" shape="206.68,962.95 211.90,956.78 216.58,949.36 220.13,941.40 221.99,933.61"/>
    </edge>
    <edge id=":614_23" function="internal">
        <lane id=":614_23_0" index="0" speed="12.00" length="30.95" width="3.40" shape="206.68,962.95 213.79,956.62 220.60,952.14 227.11,949.52 233.31,948.75"/>
    </edge>
    <edge id=":614_24" function="internal">
        <lane id=":614_24_0" index="0" speed="8.39" length="24.72" width="3.40" shape="206.68,962.95 212.48,959.46 218.06,959.75 222.31,963.38 224.12,969.90"/>
    </edge>
    <edge id=":622_0" function="internal">
        <lane id=":622_0_0" index="0" speed="6.97" length="10.38" width="3.40" shape="484.99,1115.87 482.55,1113.90 480.22,1113.05 478.01,1113.33 475.90,1114.73"/>
    </edge>
    <edge id=":622_1" function="internal">
        <lane id=":622_1_0" index="0" speed="9.21" length="21.74" width="3.40" shape="487.42,1113.49 483.79,1108.56 482.89,1103.90 484.71,1099.51 489.25,1095.40"/>
    </edge>
    <edge id=":622_2" function="internal">
        <lane id=":622_2_0" index="0" speed="6.22" length="9.24" width="3.40" shape="493.05,1101.04 491.12,1102.78 490.35,1104.65 490.73,1106.63 492.27,1108.73"/>
    </edge>
    <edge id=":622_3" function="internal">
        <lane id=":622_3_0" index="0" speed="12.00" length="22.28" width="3.40" shape="493.05,1101.04 487.88,1104.56 484.07,1107.38 480.45,1110.45 475.90,1114.73"/>
        <lane id=":622_3_1" index="1" speed="12.00" length="22.28" width="3.40" shape="491.15,1098.22 485.91,1101.80 481.94,1104.75 478.17,1107.95 473.55,1112.29"/>
    </edge>
    <edge id=":622_5" function="internal">
        <lane id=":622_5_0" index="0" speed="12.00" length="23.46" width="3.40" shape="468.83,1107.39 473.59,1102.93 477.68,1099.48 481.97,1096.27 487.35,1092.58"/>
        <lane id=":622_5_1" index="1" speed="12.00" length="23.46" width="3.40" shape="471.19,1109.84 475.88,1105.44 479.81,1102.11 483.94,1099.04 489.25,1095.40"/>
    </edge>
    <edge id=":622_7" function="internal">
        <lane id=":622_7_0" index="0" speed="9.73" length="5.39" width="3.40" shape="471.19,1109.84 475.61,1106.75"/>
    </edge>
    <edge id=":622_8" function="internal">
        <lane id=":622_8_0" index="0" speed="9.73" length="15.87" width="3.40" shape="475.61,1106.75 475.71,1106.69 480.32,1105.85 485.03,1107.32 489.84,1111.11"/>
    </edge>
    <edge id=":626_0" function="internal">
        <lane id=":626_0_0" index="0" speed="12.00" length="21.57" width="3.40" shape="657.93,1348.68 655.92,1342.87 654.40,1338.64 652.55,1334.56 649.56,1329.22"/>
        <lane id=":626_0_1" index="1" speed="12.00" length="21.57" width="3.40" shape="661.13,1347.53 659.08,1341.64 657.46,1337.20 655.52,1332.92 652.49,1327.48"/>
    </edge>
    <edge id=":626_2" function="internal">
        <lane id=":626_2_0" index="0" speed="9.03" length="6.26" width="3.40" shape="661.13,1347.53 659.84,1341.41"/>
    </edge>
    <edge id=":626_8" function="internal">
        <lane id=":626_8_0" index="0" speed="9.03" length="18.34" width="3.40" shape="659.84,1341.41 659.63,1340.41 661.06,1335.59 665.41,1333.09 672.69,1332.89"/>
    </edge>
    <edge id=":626_3" function="internal">
        <lane id=":626_3_0" index="0" speed="5.83" length="9.40" width="3.40" shape="671.95,1339.65 669.17,1339.72 667.51,1340.68 666.96,1342.52 667.53,1345.24"/>
    </edge>
    <edge id=":626_4" function="internal">
        <lane id=":626_4_0" index="0" speed="12.00" length="22.37" width="3.40" shape="672.32,1336.27 665.22,1335.08 659.55,1333.22 655.31,1330.69 652.49,1327.48"/>
    </edge>
    <edge id=":626_5" function="internal">
        <lane id=":626_5_0" index="0" speed="11.76" length="16.13" width="3.40" shape="658.33,1324.00 660.18,1325.91 663.25,1327.46 667.54,1328.66 673.05,1329.51"/>
    </edge>
    <edge id=":626_6" function="internal">
        <lane id=":626_6_0" index="0" speed="12.00" length="22.87" width="3.40" shape="658.33,1324.00 661.45,1329.62 663.59,1334.31 665.39,1339.16 667.53,1345.24"/>
        <lane id=":626_6_1" index="1" speed="12.00" length="22.87" width="3.40" shape="655.41,1325.74 658.49,1331.27 660.52,1335.76 662.24,1340.40 664.33,1346.39"/>
    </edge>
    <edge id=":63_0" function="internal">
        <lane id=":63_0_0" index="0" speed="6.98" length="11.16" width="3.40" shape="1087.33,92.00 1085.33,89.50 1083.11,88.30 1080.67,88.38 1078.00,89.74"/>
    </edge>
    <edge id=":63_1" function="internal">
        <lane id=":63_1_0" index="0" speed="12.00" length="24.12" width="3.40" shape="1087.33,92.00 1083.87,86.48 1080.74,82.20 1077.18,78.27 1072.45,73.81"/>
        <lane id=":63_1_1" index="1" speed="12.00" length="24.12" width="3.40" shape="1090.24,90.25 1086.69,84.61 1083.34,80.06 1079.56,75.87 1074.73,71.28"/>
    </edge>
    <edge id=":63_3" function="internal">
        <lane id=":63_3_0" index="0" speed="9.13" length="4.89" width="3.40" shape="1090.24,90.25 1088.35,85.74"/>
    </edge>
    <edge id=":63_16" function="internal">
        <lane id=":63_16_0" index="0" speed="9.13" length="17.60" width="3.40" shape="1088.35,85.74 1087.75,84.33 1088.05,79.51 1091.12,75.79 1096.98,73.17"/>
    </edge>
    <edge id=":63_4" function="internal">
        <lane id=":63_4_0" index="0" speed="6.09" length="9.27" width="3.40" shape="1098.85,79.71 1096.44,80.79 1095.17,82.32 1095.05,84.31 1096.07,86.75"/>
    </edge>
    <edge id=":63_5" function="internal">
        <lane id=":63_5_0" index="0" speed="12.00" length="23.89" width="3.40" shape="1098.85,79.71 1092.68,81.61 1087.86,83.56 1083.33,86.09 1078.00,89.74"/>
        <lane id=":63_5_1" index="1" speed="12.00" length="23.89" width="3.40" shape="1097.92,76.44 1091.58,78.42 1086.40,80.55 1081.50,83.25 1076.01,86.98"/>
    </edge>
    <edge id=":63_7" function="internal">
        <lane id=":63_7_0" index="0" speed="12.00" length="24.85" width="3.40" shape="1097.92,76.44 1091.49,77.54 1085.48,77.05 1079.90,74.96 1074.73,71.28"/>
    </edge>
    <edge id=":63_8" function="internal">
        <lane id=":63_8_0" index="0" speed="11.67" length="17.95" width="3.40" shape="1079.29,66.24 1083.00,68.88 1087.03,70.37 1091.38,70.71 1096.05,69.90"/>
    </edge>
    <edge id=":63_9" function="internal">
        <lane id=":63_9_0" index="0" speed="12.00" length="26.11" width="3.40" shape="1079.29,66.24 1084.32,71.07 1088.53,75.79 1092.32,80.87 1096.07,86.75"/>
        <lane id=":63_9_1" index="1" speed="12.00" length="26.11" width="3.40" shape="1077.01,68.76 1081.94,73.47 1085.94,77.93 1089.51,82.74 1093.16,88.50"/>
    </edge>
    <edge id=":63_11" function="internal">
        <lane id=":63_11_0" index="0" speed="9.18" length="6.22" width="3.40" shape="1077.01,68.76 1080.99,73.55"/>
    </edge>
    <edge id=":63_17" function="internal">
        <lane id=":63_17_0" index="0" speed="9.18" length="15.77" width="3.40" shape="1080.99,73.55 1082.14,78.18 1080.49,82.66 1076.01,86.98"/>
    </edge>
    <edge id=":63_12" function="internal">
        <lane id=":63_12_0" index="0" speed="6.18" length="9.25" width="3.40" shape="1072.03,81.47 1073.91,79.65 1074.61,77.77 1074.12,75.82 1072.45,73.81"/>
    </edge>
    <edge id=":63_13" function="internal">
        <lane id=":63_13_0" index="0" speed="12.00" length="26.22" width="3.40" shape="1072.03,81.47 1077.85,77.58 1083.48,74.52 1089.38,72.05 1096.05,69.90"/>
        <lane id=":63_13_1" index="1" speed="12.00" length="26.22" width="3.40" shape="1074.02,84.23 1079.68,80.42 1084.94,77.53 1090.48,75.24 1096.98,73.17"/>
    </edge>
    <edge id=":63_15" function="internal">
        <lane id=":63_15_0" index="0" speed="9.73" length="22.81" width="3.40" shape="1074.02,84.23 1079.55,81.36 1084.59,81.12 1089.12,83.50 1093.16,88.50"/>
    </edge>
    <edge id=":641_0" function="internal">
        <lane id=":641_0_0" index="0" speed="5.66" length="9.63" width="3.40" shape="865.49,1373.67 864.29,1370.96 862.80,1369.86 861.01,1370.37 858.94,1372.49"/>
    </edge>
    <edge id=":641_1" function="internal">
        <lane id=":641_1_0" index="0" speed="12.00" length="23.64" width="3.40" shape="865.49,1373.67 862.94,1367.74 859.33,1363.31 854.64,1360.38 848.88,1358.94"/>
    </edge>
    <edge id=":641_2" function="internal">
        <lane id=":641_2_0" index="0" speed="12.00" length="31.99" width="3.40" shape="865.49,1373.67 863.55,1365.98 862.17,1357.66 861.56,1349.27 861.88,1341.37"/>
        <lane id=":641_2_1" index="1" speed="12.00" length="31.99" width="3.40" shape="868.75,1372.69 866.82,1365.21 865.49,1357.36 864.91,1349.44 865.26,1341.77"/>
    </edge>
    <edge id=":641_4" function="internal">
        <lane id=":641_4_0" index="0" speed="10.76" length="27.57" width="3.40" shape="868.75,1372.69 867.28,1364.45 868.38,1358.04 872.07,1353.47 878.33,1350.73"/>
    </edge>
    <edge id=":641_5" function="internal">
        <lane id=":641_5_0" index="0" speed="8.36" length="16.20" width="3.40" shape="879.92,1357.34 876.59,1358.91 874.70,1361.67 874.26,1365.60 875.26,1370.72"/>
    </edge>
    <edge id=":641_6" function="internal">
        <lane id=":641_6_0" index="0" speed="12.00" length="26.47" width="3.40" shape="879.92,1357.34 873.39,1359.58 868.05,1362.81 863.40,1367.09 858.94,1372.49"/>
    </edge>
    <edge id=":641_7" function="internal">
        <lane id=":641_7_0" index="0" speed="12.00" length="30.63" width="3.40" shape="879.92,1357.34 872.37,1358.74 864.48,1359.43 856.56,1359.48 848.88,1358.94"/>
        <lane id=":641_7_1" index="1" speed="12.00" length="30.63" width="3.40" shape="879.13,1354.04 871.75,1355.42 864.27,1356.09 856.75,1356.11 849.25,1355.56"/>
    </edge>
    <edge id=":641_9" function="internal">
        <lane id=":641_9_0" index="0" speed="9.07" length="6.95" width="3.40" shape="879.13,1354.04 872.36,1354.69 872.22,1354.64"/>
    </edge>
    <edge id=":641_25" function="internal">
        <lane id=":641_25_0" index="0" speed="9.07" length="16.48" width="3.40" shape="872.22,1354.64 867.80,1352.87 865.43,1348.56 865.26,1341.77"/>
    </edge>
    <edge id=":641_10" function="internal">
        <lane id=":641_10_0" index="0" speed="5.96" length="9.32" width="3.40" shape="872.01,1342.55 872.08,1345.25 873.02,1346.96 874.84,1347.69 877.53,1347.43"/>
    </edge>
    <edge id=":641_11" function="internal">
        <lane id=":641_11_0" index="0" speed="12.00" length="29.25" width="3.40" shape="872.01,1342.55 871.63,1349.79 872.12,1356.77 873.37,1363.68 875.26,1370.72"/>
        <lane id=":641_11_1" index="1" speed="12.00" length="29.25" width="3.40" shape="868.64,1342.16 868.27,1349.62 868.81,1357.07 870.10,1364.45 872.00,1371.70"/>
    </edge>
    <edge id=":641_13" function="internal">
        <lane id=":641_13_0" index="0" speed="12.00" length="31.20" width="3.40" shape="868.64,1342.16 867.07,1349.64 864.27,1357.03 860.56,1364.05 856.23,1370.43"/>
    </edge>
    <edge id=":641_14" function="internal">
        <lane id=":641_14_0" index="0" speed="10.58" length="25.41" width="3.40" shape="868.64,1342.16 866.33,1347.60 861.54,1352.05 855.45,1354.90 849.25,1355.56"/>
    </edge>
    <edge id=":641_15" function="internal">
        <lane id=":641_15_0" index="0" speed="8.47" length="15.90" width="3.40" shape="849.99,1348.80 854.82,1348.78 858.41,1347.54 860.76,1345.07 861.88,1341.37"/>
    </edge>
    <edge id=":641_16" function="internal">
        <lane id=":641_16_0" index="0" speed="12.00" length="28.31" width="3.40" shape="849.99,1348.80 857.12,1349.37 863.84,1349.40 870.52,1348.79 877.53,1347.43"/>
        <lane id=":641_16_1" index="1" speed="12.00" length="28.31" width="3.40" shape="849.62,1352.18 856.93,1352.74 864.06,1352.74 871.14,1352.10 878.33,1350.73"/>
    </edge>
    <edge id=":641_18" function="internal">
        <lane id=":641_18_0" index="0" speed="12.00" length="4.85" width="3.40" shape="849.62,1352.18 854.32,1353.34"/>
    </edge>
    <edge id=":641_19" function="internal">
        <lane id=":641_19_0" index="0" speed="8.86" length="3.39" width="3.40" shape="849.62,1352.18 852.84,1353.24"/>
    </edge>
    <edge id=":641_26" function="internal">
        <lane id=":641_26_0" index="0" speed="12.00" length="26.78" width="3.40" shape="854.32,1353.34 857.41,1354.10 863.74,1357.99 868.61,1363.86 872.00,1371.70"/>
    </edge>
    <edge id=":641_27" function="internal">
        <lane id=":641_27_0" index="0" speed="8.86" length="21.45" width="3.40" shape="852.84,1353.24 856.09,1354.32 859.39,1358.52 859.46,1364.12 856.23,1370.43"/>
    </edge>
    <edge id=":641_20" function="internal">
        <lane id=":641_20_0" index="0" speed="5.97" length="10.41" width="3.40" shape="850.82,1366.31 852.58,1363.37 852.85,1361.16 851.62,1359.69 848.88,1358.94"/>
    </edge>
    <edge id=":641_21" function="internal">
        <lane id=":641_21_0" index="0" speed="12.00" length="27.63" width="3.40" shape="850.82,1366.31 854.94,1360.45 858.19,1354.58 860.52,1348.34 861.88,1341.37"/>
    </edge>
    <edge id=":641_22" function="internal">
        <lane id=":641_22_0" index="0" speed="12.00" length="33.21" width="3.40" shape="850.82,1366.31 856.18,1360.33 862.80,1354.76 870.11,1350.25 877.53,1347.43"/>
        <lane id=":641_22_1" index="1" speed="12.00" length="30.96" width="3.40" shape="853.53,1368.37 858.59,1362.58 864.55,1357.45 871.20,1353.36 878.33,1350.73"/>
    </edge>
    <edge id=":641_24" function="internal">
        <lane id=":641_24_0" index="0" speed="8.59" length="24.32" width="3.40" shape="853.53,1368.37 858.65,1363.98 864.00,1363.18 868.73,1365.80 872.00,1371.70"/>
    </edge>
    <edge id=":644_0" function="internal">
        <lane id=":644_0_0" index="0" speed="9.03" length="28.57" width="3.40" shape="110.57,879.14 111.99,871.43 116.47,866.80 122.85,865.86 129.94,869.21"/>
        <lane id=":644_0_1" index="1" speed="8.35" length="24.20" width="3.40" shape="113.97,878.94 114.42,871.32 116.88,867.59 121.34,867.77 127.80,871.86"/>
    </edge>
    <edge id=":644_2" function="internal">
        <lane id=":644_2_0" index="0" speed="4.21" length="4.84" width="3.40" shape="123.52,877.14 122.23,876.33 121.34,876.29 120.85,877.04 120.76,878.56"/>
        <lane id=":644_2_1" index="1" speed="6.61" length="14.52" width="3.40" shape="125.66,874.50 121.78,872.05 119.11,871.94 117.64,874.18 117.36,878.75"/>
    </edge>
    <edge id=":650_0" function="internal">
        <lane id=":650_0_0" index="0" speed="4.24" length="5.07" width="3.40" shape="254.57,726.12 253.42,724.98 252.53,724.75 251.91,725.42 251.55,727.00"/>
        <lane id=":650_0_1" index="1" speed="6.68" length="15.21" width="3.40" shape="257.21,723.99 253.76,720.57 251.10,719.87 249.24,721.89 248.17,726.63"/>
    </edge>
    <edge id=":650_2" function="internal">
        <lane id=":650_2_0" index="0" speed="9.00" length="29.02" width="3.40" shape="241.42,725.89 244.20,718.47 249.59,714.69 256.17,714.97 262.51,719.72"/>
        <lane id=":650_2_1" index="1" speed="7.69" length="20.73" width="3.40" shape="244.79,726.26 246.78,720.96 250.63,718.26 255.33,718.46 259.86,721.85"/>
    </edge>
    <edge id=":674_0" function="internal">
        <lane id=":674_0_0" index="0" speed="12.00" length="27.37" width="3.40" shape="142.36,1036.91 137.38,1041.87 133.06,1046.59 129.39,1051.74 126.37,1057.97"/>
        <lane id=":674_0_1" index="1" speed="12.00" length="27.37" width="3.40" shape="139.95,1034.51 134.86,1039.65 130.27,1044.78 126.34,1050.33 123.19,1056.74"/>
    </edge>
    <edge id=":674_2" function="internal">
        <lane id=":674_2_0" index="0" speed="12.00" length="6.48" width="3.40" shape="139.95,1034.51 134.88,1038.54"/>
    </edge>
    <edge id=":674_3" function="internal">
        <lane id=":674_3_0" index="0" speed="8.44" length="3.38" width="3.40" shape="139.95,1034.51 137.07,1036.27"/>
    </edge>
    <edge id=":674_16" function="internal">
        <lane id=":674_16_0" index="0" speed="12.00" length="26.49" width="3.40" shape="134.88,1038.54 132.66,1040.31 125.24,1043.23 117.72,1043.27 110.07,1040.43"/>
    </edge>
    <edge id=":674_17" function="internal">
        <lane id=":674_17_0" index="0" speed="8.44" length="21.26" width="3.40" shape="137.07,1036.27 134.18,1038.04 128.63,1037.84 124.35,1034.29 122.40,1027.81"/>
    </edge>
    <edge id=":674_4" function="internal">
        <lane id=":674_4_0" index="0" speed="5.59" length="9.87" width="3.40" shape="129.19,1027.43 129.73,1030.49 130.90,1031.89 132.70,1031.63 135.14,1029.70"/>
    </edge>
    <edge id=":674_5" function="internal">
        <lane id=":674_5_0" index="0" speed="12.00" length="30.17" width="3.40" shape="129.19,1027.43 129.49,1035.10 129.34,1042.94 128.41,1050.66 126.37,1057.97"/>
        <lane id=":674_5_1" index="1" speed="12.00" length="30.17" width="3.40" shape="125.79,1027.62 126.13,1035.07 126.06,1042.43 125.20,1049.66 123.19,1056.74"/>
    </edge>
    <edge id=":674_7" function="internal">
        <lane id=":674_7_0" index="0" speed="9.01" length="26.03" width="3.40" shape="125.79,1027.62 124.99,1035.14 121.86,1040.29 116.77,1042.31 110.07,1040.43"/>
    </edge>
    <edge id=":674_8" function="internal">
        <lane id=":674_8_0" index="0" speed="6.22" length="11.58" width="3.40" shape="113.37,1034.48 116.05,1035.37 117.88,1034.58 118.86,1032.13 119.01,1028.01"/>
    </edge>
    <edge id=":674_9" function="internal">
        <lane id=":674_9_0" index="0" speed="11.54" length="24.11" width="3.40" shape="113.37,1034.48 118.83,1036.46 124.28,1036.32 129.71,1034.07 135.14,1029.70"/>
        <lane id=":674_9_1" index="1" speed="12.00" length="28.54" width="3.40" shape="111.72,1037.45 118.27,1039.86 124.76,1039.77 131.19,1037.19 137.55,1032.10"/>
    </edge>
    <edge id=":674_11" function="internal">
        <lane id=":674_11_0" index="0" speed="10.97" length="24.63" width="3.40" shape="111.72,1037.45 118.28,1041.90 122.38,1046.60 124.02,1051.55 123.19,1056.74"/>
    </edge>
    <edge id=":674_12" function="internal">
        <lane id=":674_12_0" index="0" speed="8.63" length="14.86" width="3.40" shape="116.85,1054.29 117.06,1051.69 115.73,1049.01 112.85,1046.25 108.42,1043.40"/>
    </edge>
    <edge id=":674_13" function="internal">
        <lane id=":674_13_0" index="0" speed="12.00" length="27.28" width="3.40" shape="116.85,1054.29 119.32,1047.62 121.19,1041.30 122.28,1034.85 122.40,1027.81"/>
    </edge>
    <edge id=":674_14" function="internal">
        <lane id=":674_14_0" index="0" speed="12.00" length="30.16" width="3.40" shape="116.85,1054.29 120.23,1047.51 124.70,1041.15 129.81,1035.21 135.14,1029.70"/>
        <lane id=":674_14_1" index="1" speed="12.00" length="30.16" width="3.40" shape="120.02,1055.52 123.29,1048.92 127.48,1042.96 132.33,1037.43 137.55,1032.10"/>
    </edge>
    <edge id=":678_0" function="internal">
        <lane id=":678_0_0" index="0" speed="8.25" length="15.01" width="3.40" shape="226.25,1197.93 224.92,1192.65 223.18,1189.03 221.01,1187.05 218.42,1186.72"/>
    </edge>
    <edge id=":678_1" function="internal">
        <lane id=":678_1_0" index="0" speed="12.00" length="27.81" width="3.40" shape="226.25,1197.93 224.98,1190.84 223.94,1184.08 223.17,1177.29 222.77,1170.11"/>
        <lane id=":678_1_1" index="1" speed="12.00" length="27.81" width="3.40" shape="229.59,1197.32 228.34,1190.31 227.31,1183.73 226.56,1177.11 226.17,1170.01"/>
    </edge>
    <edge id=":678_3" function="internal">
        <lane id=":678_3_0" index="0" speed="8.58" length="3.89" width="3.40" shape="229.59,1197.32 229.73,1193.43"/>
    </edge>
    <edge id=":678_16" function="internal">
        <lane id=":678_16_0" index="0" speed="8.58" length="20.45" width="3.40" shape="229.73,1193.43 229.82,1190.57 232.86,1186.08 238.01,1184.38 244.57,1185.99"/>
    </edge>
    <edge id=":678_4" function="internal">
        <lane id=":678_4_0" index="0" speed="5.65" length="9.65" width="3.40" shape="241.58,1192.09 238.76,1191.13 236.94,1191.48 236.12,1193.13 236.28,1196.10"/>
    </edge>
    <edge id=":678_5" function="internal">
        <lane id=":678_5_0" index="0" speed="12.00" length="25.35" width="3.40" shape="241.58,1192.09 235.55,1189.16 230.32,1187.11 224.93,1186.21 218.42,1186.72"/>
        <lane id=":678_5_1" index="1" speed="12.00" length="25.35" width="3.40" shape="243.07,1189.04 236.72,1186.06 230.78,1183.91 224.67,1182.91 217.83,1183.37"/>
    </edge>
    <edge id=":678_7" function="internal">
        <lane id=":678_7_0" index="0" speed="12.00" length="26.68" width="3.40" shape="243.07,1189.04 235.79,1184.80 230.54,1180.22 227.33,1175.29 226.17,1170.01"/>
    </edge>
    <edge id=":678_8" function="internal">
        <lane id=":678_8_0" index="0" speed="11.54" length="19.31" width="3.40" shape="232.96,1169.83 233.85,1173.19 236.33,1176.50 240.40,1179.74 246.06,1182.93"/>
    </edge>
    <edge id=":678_9" function="internal">
        <lane id=":678_9_0" index="0" speed="12.00" length="26.77" width="3.40" shape="232.96,1169.83 233.35,1176.77 234.05,1183.02 235.04,1189.25 236.28,1196.10"/>
        <lane id=":678_9_1" index="1" speed="12.00" length="26.77" width="3.40" shape="229.57,1169.92 229.95,1176.94 230.68,1183.37 231.69,1189.78 232.94,1196.71"/>
    </edge>
    <edge id=":678_11" function="internal">
        <lane id=":678_11_0" index="0" speed="9.91" length="4.62" width="3.40" shape="229.57,1169.92 229.01,1174.51"/>
    </edge>
    <edge id=":678_17" function="internal">
        <lane id=":678_17_0" index="0" speed="9.91" length="15.13" width="3.40" shape="229.01,1174.51 228.95,1175.01 226.79,1178.95 223.08,1181.73 217.83,1183.37"/>
    </edge>
    <edge id=":678_12" function="internal">
        <lane id=":678_12_0" index="0" speed="7.18" length="9.92" width="3.40" shape="216.66,1176.67 219.39,1175.85 221.31,1174.48 222.44,1172.57 222.77,1170.11"/>
    </edge>
    <edge id=":678_13" function="internal">
        <lane id=":678_13_0" index="0" speed="12.00" length="29.49" width="3.40" shape="216.66,1176.67 224.14,1176.30 231.69,1177.50 239.06,1179.86 246.06,1182.93"/>
        <lane id=":678_13_1" index="1" speed="12.00" length="29.49" width="3.40" shape="217.24,1180.02 224.41,1179.60 231.23,1180.71 237.89,1182.96 244.57,1185.99"/>
    </edge>
    <edge id=":678_15" function="internal">
        <lane id=":678_15_0" index="0" speed="10.65" length="25.75" width="3.40" shape="217.24,1180.02 222.82,1180.25 227.30,1183.12 230.67,1188.60 232.94,1196.71"/>
    </edge>
    <edge id=":680_0" function="internal">
        <lane id=":680_0_0" index="0" speed="9.41" length="14.64" width="3.40" shape="349.71,1236.32 346.61,1238.62 343.33,1239.74 339.87,1239.68 336.22,1238.44"/>
        <lane id=":680_0_1" index="1" speed="8.04" length="10.46" width="3.40" shape="347.35,1233.87 345.14,1235.52 342.79,1236.32 340.32,1236.28 337.71,1235.39"/>
    </edge>
    <edge id=":680_2" function="internal">
        <lane id=":680_2_0" index="0" speed="4.08" length="2.09" width="3.40" shape="340.70,1229.28 341.22,1229.46 341.72,1229.47 342.19,1229.31 342.63,1228.98"/>
        <lane id=":680_2_1" index="1" speed="6.37" length="6.28" width="3.40" shape="339.21,1232.33 340.77,1232.87 342.26,1232.89 343.66,1232.41 344.99,1231.43"/>
    </edge>
    <edge id=":834_0" function="internal">
        <lane id=":834_0_0" index="0" speed="8.15" length="11.12" width="3.40" shape="1476.94,845.79 1474.87,844.43 1472.45,843.97 1469.69,844.40 1466.57,845.72"/>
    </edge>
    <edge id=":834_1" function="internal">
        <lane id=":834_1_0" index="0" speed="12.00" length="20.91" width="3.40" shape="1476.94,845.79 1472.57,841.47 1469.62,838.04 1467.07,834.30 1463.86,829.04"/>
        <lane id=":834_1_1" index="1" speed="12.00" length="20.91" width="3.40" shape="1479.28,843.33 1475.00,839.12 1472.25,835.93 1469.89,832.43 1466.77,827.28"/>
    </edge>
    <edge id=":834_3" function="internal">
        <lane id=":834_3_0" index="0" speed="12.00" length="19.09" width="3.40" shape="1472.59,823.76 1475.45,828.50 1477.56,831.66 1480.03,834.53 1483.97,838.40"/>
        <lane id=":834_3_1" index="1" speed="12.00" length="19.09" width="3.40" shape="1469.68,825.52 1472.68,830.49 1474.90,833.80 1477.49,836.81 1481.63,840.86"/>
    </edge>
    <edge id=":834_5" function="internal">
        <lane id=":834_5_0" index="0" speed="9.38" length="5.54" width="3.40" shape="1469.68,825.52 1471.84,830.62"/>
    </edge>
    <edge id=":834_8" function="internal">
        <lane id=":834_8_0" index="0" speed="9.38" length="15.05" width="3.40" shape="1471.84,830.62 1471.90,830.75 1471.85,835.36 1469.54,839.35 1464.96,842.72"/>
    </edge>
    <edge id=":834_6" function="internal">
        <lane id=":834_6_0" index="0" speed="6.47" length="9.20" width="3.40" shape="1461.75,836.73 1463.80,835.22 1464.83,833.44 1464.85,831.38 1463.86,829.04"/>
    </edge>
    <edge id=":834_7" function="internal">
        <lane id=":834_7_0" index="0" speed="10.68" length="19.68" width="3.40" shape="1463.36,839.72 1468.59,837.60 1473.38,837.08 1477.73,838.17 1481.63,840.86"/>
    </edge>
    <edge id=":865_0" function="internal">
        <lane id=":865_0_0" index="0" speed="9.12" length="26.91" width="3.40" shape="741.28,1527.09 735.63,1532.03 729.78,1533.07 724.50,1530.31 720.61,1523.90"/>
        <lane id=":865_0_1" index="1" speed="8.12" length="20.98" width="3.40" shape="738.58,1525.03 734.10,1529.57 730.14,1530.70 726.71,1528.43 723.81,1522.75"/>
    </edge>
    <edge id=":865_2" function="internal">
        <lane id=":865_2_0" index="0" speed="4.11" length="4.20" width="3.40" shape="730.21,1520.46 730.79,1521.59 731.48,1522.05 732.27,1521.82 733.17,1520.92"/>
        <lane id=":865_2_1" index="1" speed="6.43" length="12.59" width="3.40" shape="727.01,1521.60 728.75,1525.01 730.81,1526.37 733.18,1525.70 735.87,1522.98"/>
    </edge>
    <edge id=":87_0" function="internal">
        <lane id=":87_0_0" index="0" speed="6.51" length="11.29" width="3.40" shape="1194.85,61.28 1192.41,60.22 1190.31,60.70 1188.57,62.72 1187.19,66.27"/>
    </edge>
    <edge id=":87_1" function="internal">
        <lane id=":87_1_0" index="0" speed="12.00" length="23.27" width="3.40" shape="1194.85,61.28 1190.02,58.73 1184.69,57.44 1178.84,57.43 1172.49,58.68"/>
        <lane id=":87_1_1" index="1" speed="12.00" length="26.28" width="3.40" shape="1196.80,58.49 1191.29,55.56 1185.25,54.07 1178.67,54.02 1171.56,55.41"/>
    </edge>
    <edge id=":87_3" function="internal">
        <lane id=":87_3_0" index="0" speed="12.00" length="32.31" width="3.40" shape="1169.69,48.87 1178.33,47.21 1186.37,47.33 1193.82,49.23 1200.68,52.91"/>
        <lane id=":87_3_1" index="1" speed="12.00" length="29.30" width="3.40" shape="1170.63,52.14 1178.50,50.62 1185.81,50.70 1192.56,52.40 1198.74,55.70"/>
    </edge>
    <edge id=":87_5" function="internal">
        <lane id=":87_5_0" index="0" speed="9.02" length="8.77" width="3.40" shape="1170.63,52.14 1178.38,50.99 1179.25,51.32"/>
    </edge>
    <edge id=":87_8" function="internal">
        <lane id=":87_8_0" index="0" speed="9.02" length="17.17" width="3.40" shape="1179.25,51.32 1183.18,52.81 1185.02,57.60 1183.91,65.36"/>
    </edge>
    <edge id=":87_6" function="internal">
        <lane id=":87_6_0" index="0" speed="5.73" length="9.51" width="3.40" shape="1177.37,63.53 1177.77,60.68 1177.10,58.92 1175.34,58.26 1172.49,58.68"/>
    </edge>
    <edge id=":87_7" function="internal">
        <lane id=":87_7_0" index="0" speed="9.43" length="25.17" width="3.40" shape="1180.64,64.44 1183.65,57.20 1187.66,53.32 1192.70,52.82 1198.74,55.70"/>
    </edge>
    <edge id=":888_0" function="internal">
        <lane id=":888_0_0" index="0" speed="9.14" length="26.53" width="3.40" shape="75.32,1211.85 67.90,1211.70 62.93,1208.62 60.87,1203.15 62.16,1195.84"/>
        <lane id=":888_0_1" index="1" speed="8.08" length="20.40" width="3.40" shape="74.73,1208.50 68.58,1208.76 64.97,1206.94 63.88,1203.05 65.33,1197.07"/>
    </edge>
    <edge id=":888_2" function="internal">
        <lane id=":888_2_0" index="0" speed="4.10" length="4.08" width="3.40" shape="71.67,1199.52 71.39,1200.71 71.60,1201.49 72.32,1201.86 73.55,1201.80"/>
        <lane id=":888_2_1" index="1" speed="6.41" length="12.24" width="3.40" shape="68.50,1198.29 67.63,1201.88 68.29,1204.22 70.45,1205.31 74.14,1205.15"/>
    </edge>
    <edge id=":93_0" function="internal">
        <lane id=":93_0_0" index="0" speed="12.00" length="29.64" width="3.40" shape="1064.10,294.26 1059.65,300.13 1055.74,306.23 1052.18,312.55 1048.76,319.11"/>
        <lane id=":93_0_1" index="1" speed="12.00" length="29.64" width="3.40" shape="1061.49,292.08 1056.97,298.06 1052.92,304.37 1049.22,310.91 1045.74,317.56"/>
    </edge>
    <edge id=":93_2" function="internal">
        <lane id=":93_2_0" index="0" speed="12.00" length="4.58" width="3.40" shape="1061.49,292.08 1058.12,295.20"/>
    </edge>
    <edge id=":93_3" function="internal">
        <lane id=":93_3_0" index="0" speed="10.20" length="3.41" width="3.40" shape="1061.49,292.08 1058.84,294.23"/>
    </edge>
    <edge id=":93_16" function="internal">
        <lane id=":93_16_0" index="0" speed="12.00" length="26.06" width="3.40" shape="1058.12,295.20 1055.98,297.18 1049.38,301.08 1042.16,304.02 1034.81,306.23"/>
    </edge>
    <edge id=":93_17" function="internal">
        <lane id=":93_17_0" index="0" speed="10.20" length="21.34" width="3.40" shape="1058.84,294.23 1057.02,295.70 1051.95,296.51 1046.30,294.53 1040.04,289.75"/>
    </edge>
    <edge id=":93_4" function="internal">
        <lane id=":93_4_0" index="0" speed="7.64" length="13.40" width="3.40" shape="1044.71,284.80 1048.37,287.76 1051.52,289.23 1054.15,289.22 1056.26,287.73"/>
    </edge>
    <edge id=":93_5" function="internal">
        <lane id=":93_5_0" index="0" speed="12.00" length="37.36" width="3.40" shape="1044.71,284.80 1050.43,292.10 1053.01,300.25 1052.45,309.25 1048.76,319.11"/>
        <lane id=":93_5_1" index="1" speed="12.00" length="32.95" width="3.40" shape="1042.38,287.27 1047.35,293.67 1049.57,300.84 1049.03,308.81 1045.74,317.56"/>
    </edge>
    <edge id=":93_7" function="internal">
        <lane id=":93_7_0" index="0" speed="9.05" length="26.17" width="3.40" shape="1042.38,287.27 1046.21,293.11 1045.80,298.58 1041.78,303.13 1034.81,306.23"/>
    </edge>
    <edge id=":93_8" function="internal">
        <lane id=":93_8_0" index="0" speed="6.27" length="11.74" width="3.40" shape="1033.06,299.66 1037.02,298.22 1039.11,296.50 1039.34,294.50 1037.71,292.22"/>
    </edge>
    <edge id=":93_9" function="internal">
        <lane id=":93_9_0" index="0" speed="12.00" length="27.59" width="3.40" shape="1033.06,299.66 1039.87,297.79 1045.89,295.61 1051.30,292.48 1056.26,287.73"/>
        <lane id=":93_9_1" index="1" speed="12.00" length="27.59" width="3.40" shape="1033.94,302.95 1041.01,300.90 1047.63,298.35 1053.64,294.83 1058.88,289.91"/>
    </edge>
    <edge id=":93_11" function="internal">
        <lane id=":93_11_0" index="0" speed="8.43" length="24.65" width="3.40" shape="1033.94,302.95 1040.70,302.79 1045.40,305.76 1047.32,310.98 1045.74,317.56"/>
    </edge>
    <edge id=":93_12" function="internal">
        <lane id=":93_12_0" index="0" speed="5.59" length="9.88" width="3.40" shape="1039.68,314.47 1040.77,311.55 1040.46,309.75 1038.77,309.07 1035.69,309.52"/>
    </edge>
    <edge id=":93_13" function="internal">
        <lane id=":93_13_0" index="0" speed="12.00" length="26.51" width="3.40" shape="1039.68,314.47 1042.95,306.58 1044.09,299.83 1043.13,294.22 1040.04,289.75"/>
    </edge>
    <edge id=":93_14" function="internal">
        <lane id=":93_14_0" index="0" speed="12.00" length="31.14" width="3.40" shape="1039.68,314.47 1043.29,307.61 1047.28,300.64 1051.61,293.90 1056.26,287.73"/>
        <lane id=":93_14_1" index="1" speed="12.00" length="31.14" width="3.40" shape="1042.71,316.01 1046.26,309.26 1050.10,302.50 1054.29,295.98 1058.88,289.91"/>
    </edge>
    <edge id=":98_0" function="internal">
        <lane id=":98_0_0" index="0" speed="12.00" length="21.56" width="3.40" shape="1145.96,1038.55 1140.44,1035.70 1135.18,1034.01 1130.18,1033.47 1125.43,1034.08"/>
    </edge>
    <edge id=":98_1" function="internal">
        <lane id=":98_1_0" index="0" speed="12.00" length="28.62" width="3.40" shape="1145.96,1038.55 1139.80,1034.29 1134.32,1029.28 1129.75,1023.50 1126.35,1016.92"/>
        <lane id=":98_1_1" index="1" speed="12.00" length="28.62" width="3.40" shape="1147.72,1035.65 1141.79,1031.65 1136.78,1027.21 1132.70,1022.00 1129.52,1015.68"/>
    </edge>
    <edge id=":98_3" function="internal">
        <lane id=":98_3_0" index="0" speed="9.02" length="25.11" width="3.40" shape="1147.72,1035.65 1141.90,1030.94 1139.97,1026.25 1141.95,1021.59 1147.83,1016.95"/>
    </edge>
    <edge id=":98_4" function="internal">
        <lane id=":98_4_0" index="0" speed="5.79" length="9.44" width="3.40" shape="1151.29,1022.80 1149.08,1024.55 1148.34,1026.30 1149.06,1028.06 1151.25,1029.83"/>
    </edge>
    <edge id=":98_5" function="internal">
        <lane id=":98_5_0" index="0" speed="12.00" length="27.83" width="3.40" shape="1151.29,1022.80 1144.98,1026.36 1138.77,1029.42 1132.35,1031.98 1125.43,1034.08"/>
        <lane id=":98_5_1" index="1" speed="12.00" length="27.83" width="3.40" shape="1149.56,1019.88 1143.39,1023.38 1137.48,1026.31 1131.36,1028.75 1124.59,1030.78"/>
    </edge>
    <edge id=":98_7" function="internal">
        <lane id=":98_7_0" index="0" speed="9.76" length="7.50" width="3.40" shape="1149.56,1019.88 1142.70,1022.93"/>
    </edge>
    <edge id=":98_16" function="internal">
        <lane id=":98_16_0" index="0" speed="9.76" length="16.69" width="3.40" shape="1142.70,1022.93 1137.08,1023.24 1132.68,1020.83 1129.52,1015.68"/>
    </edge>
    <edge id=":98_8" function="internal">
        <lane id=":98_8_0" index="0" speed="7.03" length="11.96" width="3.40" shape="1135.85,1013.20 1137.31,1015.35 1139.51,1016.20 1142.44,1015.76 1146.10,1014.02"/>
    </edge>
    <edge id=":98_9" function="internal">
        <lane id=":98_9_0" index="0" speed="12.00" length="24.32" width="3.40" shape="1135.85,1013.20 1138.59,1019.00 1141.71,1023.06 1145.75,1026.35 1151.25,1029.83"/>
        <lane id=":98_9_1" index="1" speed="12.00" length="24.32" width="3.40" shape="1132.69,1014.44 1135.65,1020.50 1139.25,1025.14 1143.77,1029.00 1149.49,1032.74"/>
    </edge>
    <edge id=":98_11" function="internal">
        <lane id=":98_11_0" index="0" speed="9.33" length="21.43" width="3.40" shape="1132.69,1014.44 1134.08,1020.32 1133.20,1025.01 1130.03,1028.49 1124.59,1030.78"/>
    </edge>
    <edge id=":98_12" function="internal">
        <lane id=":98_12_0" index="0" speed="6.41" length="9.47" width="3.40" shape="1122.89,1024.20 1125.26,1023.19 1126.62,1021.64 1126.99,1019.55 1126.35,1016.92"/>
    </edge>
    <edge id=":98_13" function="internal">
        <lane id=":98_13_0" index="0" speed="12.00" length="25.92" width="3.40" shape="1122.89,1024.20 1129.39,1022.27 1134.90,1020.09 1140.20,1017.41 1146.10,1014.02"/>
        <lane id=":98_13_1" index="1" speed="12.00" length="25.92" width="3.40" shape="1123.74,1027.49 1130.38,1025.51 1136.19,1023.20 1141.79,1020.39 1147.83,1016.95"/>
    </edge>
    <edge id=":98_15" function="internal">
        <lane id=":98_15_0" index="0" speed="12.00" length="5.16" width="3.40" shape="1123.74,1027.49 1128.85,1026.80"/>
    </edge>
    <edge id=":98_17" function="internal">
        <lane id=":98_17_0" index="0" speed="12.00" length="21.81" width="3.40" shape="1128.85,1026.80 1129.85,1026.66 1136.18,1027.26 1142.72,1029.29 1149.49,1032.74"/>
    </edge>

    <edge id="-1007" from="626" to="865" priority="-1">
        <lane id="-1007_0" index="0" speed="12.00" length="186.09" width="3.40" shape="667.53,1345.24 730.21,1520.46"/>
        <lane id="-1007_1" index="1" speed="12.00" length="186.09" width="3.40" shape="664.33,1346.39 727.01,1521.60"/>
    </edge>
    <edge id="-1012" from="888" to="674" priority="-1">
        <lane id="-1012_0" index="0" speed="12.00" length="151.75" width="3.40" shape="62.16,1195.84 116.85,1054.29"/>
        <lane id="-1012_1" index="1" speed="12.00" length="151.75" width="3.40" shape="65.33,1197.07 120.02,1055.52"/>
    </edge>
    <edge id="-1013" from="644" to="674" priority="-1">
        <lane id="-1013_0" index="0" speed="12.00" length="149.11" width="3.40" shape="120.76,878.56 129.19,1027.43"/>
        <lane id="-1013_1" index="1" speed="12.00" length="149.11" width="3.40" shape="117.36,878.75 125.79,1027.62"/>
    </edge>
    <edge id="-103" from="102" to="54" priority="-1">
        <lane id="-103_0" index="0" speed="12.00" length="174.97" width="3.40" shape="905.93,918.36 1080.86,914.68"/>
        <lane id="-103_1" index="1" speed="12.00" length="174.97" width="3.40" shape="906.00,921.76 1080.93,918.08"/>
    </edge>
    <edge id="-1067" from="1066" to="674" priority="-1">
        <lane id="-1067_0" index="0" speed="12.00" length="126.86" width="3.40" shape="2.48,972.87 113.37,1034.48"/>
        <lane id="-1067_1" index="1" speed="12.00" length="126.86" width="3.40" shape="0.83,975.84 111.72,1037.45"/>
    </edge>
    <edge id="-107" from="87" to="63" priority="-1">
        <lane id="-107_0" index="0" speed="12.00" length="76.59" width="3.40" shape="1172.49,58.68 1098.85,79.71"/>
        <lane id="-107_1" index="1" speed="12.00" length="76.59" width="3.40" shape="1171.56,55.41 1097.92,76.44"/>
    </edge>
    <edge id="-109" from="47" to="87" priority="-1">
        <lane id="-109_0" index="0" speed="12.00" length="136.15" width="3.40" shape="1306.59,139.08 1194.85,61.28"/>
        <lane id="-109_1" index="1" speed="12.00" length="136.15" width="3.40" shape="1308.53,136.29 1196.80,58.49"/>
    </edge>
    <edge id="-111" from="110" to="93" priority="-1">
        <lane id="-111_0" index="0" speed="12.00" length="182.58" width="3.40" shape="856.63,346.63 1033.06,299.66"/>
        <lane id="-111_1" index="1" speed="12.00" length="182.58" width="3.40" shape="857.50,349.92 1033.94,302.95"/>
    </edge>
    <edge id="-125" from="124" to="93" priority="-1">
        <lane id="-125_0" index="0" speed="12.00" length="134.50" width="3.40" shape="946.89,192.49 1044.71,284.80"/>
        <lane id="-125_1" index="1" speed="12.00" length="134.50" width="3.40" shape="944.56,194.96 1042.38,287.27"/>
    </edge>
    <edge id="-15" from="14" to="1" priority="-1">
        <lane id="-15_0" index="0" speed="12.00" length="142.72" width="3.40" shape="878.75,756.56 913.41,618.11"/>
        <lane id="-15_1" index="1" speed="12.00" length="142.72" width="3.40" shape="882.05,757.38 916.71,618.93"/>
    </edge>
    <edge id="-17" from="14" to="4" priority="-1">
        <lane id="-17_0" index="0" speed="12.00" length="162.81" width="3.40" shape="866.39,767.95 728.76,680.98"/>
        <lane id="-17_1" index="1" speed="12.00" length="162.81" width="3.40" shape="868.21,765.07 730.58,678.10"/>
    </edge>
    <edge id="-183" from="182" to="93" priority="-1">
        <lane id="-183_0" index="0" speed="12.00" length="114.74" width="3.40" shape="987.46,416.63 1039.68,314.47"/>
        <lane id="-183_1" index="1" speed="12.00" length="114.74" width="3.40" shape="990.48,418.18 1042.71,316.01"/>
    </edge>
    <edge id="-20" from="19" to="6" priority="-1">
        <lane id="-20_0" index="0" speed="12.00" length="137.58" width="3.40" shape="1229.43,356.94 1148.76,468.39"/>
        <lane id="-20_1" index="1" speed="12.00" length="137.58" width="3.40" shape="1226.67,354.95 1146.01,466.40"/>
    </edge>
    <edge id="-22" from="21" to="6" priority="-1">
        <lane id="-22_0" index="0" speed="12.00" length="211.31" width="3.40" shape="1348.21,558.18 1149.63,485.96"/>
        <lane id="-22_1" index="1" speed="12.00" length="211.31" width="3.40" shape="1349.37,554.99 1150.79,482.76"/>
    </edge>
    <edge id="-291" from="290" to="102" priority="-1">
        <lane id="-291_0" index="0" speed="12.00" length="146.79" width="3.40" shape="752.40,854.89 887.34,912.68"/>
        <lane id="-291_1" index="1" speed="12.00" length="146.79" width="3.40" shape="751.07,858.02 886.01,915.80"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="12.00" length="114.34" width="3.40" shape="838.75,505.17 916.00,589.46"/>
        <lane id="-3_1" index="1" speed="12.00" length="114.34" width="3.40" shape="836.24,507.47 913.50,591.76"/>
    </edge>
    <edge id="-303" from="302" to="102" priority="-1">
        <lane id="-303_0" index="0" speed="12.00" length="182.42" width="3.40" shape="737.95,1038.05 884.15,928.95"/>
        <lane id="-303_1" index="1" speed="12.00" length="182.42" width="3.40" shape="739.98,1040.77 886.18,931.67"/>
    </edge>
    <edge id="-305" from="304" to="56" priority="-1">
        <lane id="-305_0" index="0" speed="12.00" length="193.09" width="3.40" shape="1405.68,735.28 1223.71,799.86"/>
        <lane id="-305_1" index="1" speed="12.00" length="193.09" width="3.40" shape="1404.54,732.07 1222.57,796.66"/>
    </edge>
    <edge id="-307" from="290" to="4" priority="-1">
        <lane id="-307_0" index="0" speed="12.00" length="158.27" width="3.40" shape="731.30,842.50 712.63,685.34"/>
        <lane id="-307_1" index="1" speed="12.00" length="158.27" width="3.40" shape="734.68,842.10 716.01,684.94"/>
    </edge>
    <edge id="-309" from="124" to="63" priority="-1">
        <lane id="-309_0" index="0" speed="12.00" length="161.64" width="3.40" shape="940.98,176.09 1072.03,81.47"/>
        <lane id="-309_1" index="1" speed="12.00" length="161.64" width="3.40" shape="942.97,178.85 1074.02,84.23"/>
    </edge>
    <edge id="-319" from="318" to="63" priority="-1">
        <lane id="-319_0" index="0" speed="12.00" length="104.46" width="3.40" shape="1001.78,-3.78 1079.29,66.24"/>
        <lane id="-319_1" index="1" speed="12.00" length="104.46" width="3.40" shape="999.50,-1.26 1077.01,68.76"/>
    </edge>
    <edge id="-320" from="124" to="110" priority="-1">
        <lane id="-320_0" index="0" speed="12.00" length="162.82" width="3.40" shape="932.41,201.10 854.70,344.18"/>
        <lane id="-320_1" index="1" speed="12.00" length="162.82" width="3.40" shape="929.42,199.48 851.71,342.56"/>
    </edge>
    <edge id="-323" from="2" to="182" priority="-1">
        <lane id="-323_0" index="0" speed="12.00" length="169.96" width="3.40" shape="834.68,493.38 986.70,417.38"/>
        <lane id="-323_1" index="1" speed="12.00" length="169.96" width="3.40" shape="836.20,496.42 988.22,420.42"/>
    </edge>
    <edge id="-328" from="327" to="98" priority="-1">
        <lane id="-328_0" index="0" speed="12.00" length="105.14" width="3.40" shape="1235.87,1093.06 1145.96,1038.55"/>
        <lane id="-328_1" index="1" speed="12.00" length="105.14" width="3.40" shape="1237.63,1090.15 1147.72,1035.65"/>
    </edge>
    <edge id="-334" from="333" to="98" priority="-1">
        <lane id="-334_0" index="0" speed="12.00" length="170.33" width="3.40" shape="1297.91,936.12 1151.29,1022.80"/>
        <lane id="-334_1" index="1" speed="12.00" length="170.33" width="3.40" shape="1296.18,933.19 1149.56,1019.88"/>
    </edge>
    <edge id="-340" from="339" to="98" priority="-1">
        <lane id="-340_0" index="0" speed="12.00" length="186.44" width="3.40" shape="942.33,1070.63 1122.89,1024.20"/>
        <lane id="-340_1" index="1" speed="12.00" length="186.44" width="3.40" shape="943.18,1073.92 1123.74,1027.49"/>
    </edge>
    <edge id="-341" from="302" to="290" priority="-1">
        <lane id="-341_0" index="0" speed="12.00" length="167.13" width="3.40" shape="722.08,1034.38 731.93,867.55"/>
        <lane id="-341_1" index="1" speed="12.00" length="167.13" width="3.40" shape="725.47,1034.58 735.32,867.75"/>
    </edge>
    <edge id="-357" from="356" to="290" priority="-1">
        <lane id="-357_0" index="0" speed="12.00" length="202.55" width="3.40" shape="524.21,829.95 725.95,848.01"/>
        <lane id="-357_1" index="1" speed="12.00" length="202.55" width="3.40" shape="523.90,833.34 725.64,851.40"/>
    </edge>
    <edge id="-36" from="35" to="6" priority="-1">
        <lane id="-36_0" index="0" speed="12.00" length="172.58" width="3.40" shape="1157.72,662.73 1134.05,491.78"/>
        <lane id="-36_1" index="1" speed="12.00" length="172.58" width="3.40" shape="1161.08,662.26 1137.41,491.32"/>
    </edge>
    <edge id="-42" from="41" to="14" priority="-1">
        <lane id="-42_0" index="0" speed="12.00" length="152.11" width="3.40" shape="1044.74,781.19 892.70,776.29"/>
        <lane id="-42_1" index="1" speed="12.00" length="152.11" width="3.40" shape="1044.85,777.79 892.81,772.90"/>
    </edge>
    <edge id="-46" from="45" to="19" priority="-1">
        <lane id="-46_0" index="0" speed="12.00" length="149.59" width="3.40" shape="1159.81,195.16 1226.60,329.02"/>
        <lane id="-46_1" index="1" speed="12.00" length="149.59" width="3.40" shape="1156.77,196.68 1223.55,330.53"/>
    </edge>
    <edge id="-473" from="472" to="356" priority="-1">
        <lane id="-473_0" index="0" speed="12.00" length="117.99" width="3.40" shape="380.52,847.75 497.40,831.60"/>
        <lane id="-473_1" index="1" speed="12.00" length="117.99" width="3.40" shape="380.99,851.12 497.86,834.97"/>
    </edge>
    <edge id="-48" from="47" to="19" priority="-1">
        <lane id="-48_0" index="0" speed="12.00" length="186.99" width="3.40" shape="1322.54,164.39 1242.37,333.33"/>
        <lane id="-48_1" index="1" speed="12.00" length="186.99" width="3.40" shape="1319.47,162.93 1239.30,331.87"/>
    </edge>
    <edge id="-489" from="488" to="356" priority="-1">
        <lane id="-489_0" index="0" speed="12.00" length="106.95" width="3.40" shape="452.10,941.44 502.60,847.17"/>
        <lane id="-489_1" index="1" speed="12.00" length="106.95" width="3.40" shape="455.09,943.05 505.59,848.77"/>
    </edge>
    <edge id="-493" from="492" to="302" priority="-1">
        <lane id="-493_0" index="0" speed="12.00" length="193.53" width="3.40" shape="588.24,1198.16 718.00,1054.59"/>
        <lane id="-493_1" index="1" speed="12.00" length="193.53" width="3.40" shape="590.76,1200.44 720.53,1056.87"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" speed="12.00" length="181.16" width="3.40" shape="732.11,656.23 905.45,603.59"/>
        <lane id="-5_1" index="1" speed="12.00" length="181.16" width="3.40" shape="733.09,659.48 906.44,606.84"/>
    </edge>
    <edge id="-50" from="49" to="19" priority="-1">
        <lane id="-50_0" index="0" speed="12.00" length="103.12" width="3.40" shape="1347.09,357.62 1244.07,353.09"/>
        <lane id="-50_1" index="1" speed="12.00" length="103.12" width="3.40" shape="1347.24,354.22 1244.22,349.70"/>
    </edge>
    <edge id="-508" from="507" to="339" priority="-1">
        <lane id="-508_0" index="0" speed="12.00" length="106.84" width="3.40" shape="1015.14,1166.78 936.34,1094.63"/>
        <lane id="-508_1" index="1" speed="12.00" length="106.84" width="3.40" shape="1017.43,1164.28 938.63,1092.12"/>
    </edge>
    <edge id="-51" from="35" to="21" priority="-1">
        <lane id="-51_0" index="0" speed="12.00" length="201.00" width="3.40" shape="1174.37,664.54 1348.76,564.61"/>
        <lane id="-51_1" index="1" speed="12.00" length="201.00" width="3.40" shape="1176.06,667.49 1350.45,567.56"/>
    </edge>
    <edge id="-510" from="509" to="339" priority="-1">
        <lane id="-510_0" index="0" speed="12.00" length="90.90" width="3.40" shape="885.02,1175.66 917.78,1090.87"/>
        <lane id="-510_1" index="1" speed="12.00" length="90.90" width="3.40" shape="888.19,1176.88 920.96,1092.10"/>
    </edge>
    <edge id="-52" from="49" to="21" priority="-1">
        <lane id="-52_0" index="0" speed="12.00" length="186.92" width="3.40" shape="1358.89,358.51 1371.58,545.00"/>
        <lane id="-52_1" index="1" speed="12.00" length="186.92" width="3.40" shape="1355.49,358.74 1368.19,545.23"/>
    </edge>
    <edge id="-53" from="41" to="35" priority="-1">
        <lane id="-53_0" index="0" speed="12.00" length="123.16" width="3.40" shape="1064.39,759.98 1155.65,677.28"/>
        <lane id="-53_1" index="1" speed="12.00" length="123.16" width="3.40" shape="1066.67,762.50 1157.93,679.80"/>
    </edge>
    <edge id="-55" from="54" to="41" priority="-1">
        <lane id="-55_0" index="0" speed="12.00" length="118.72" width="3.40" shape="1084.62,905.82 1052.79,791.45"/>
        <lane id="-55_1" index="1" speed="12.00" length="118.72" width="3.40" shape="1087.90,904.91 1056.07,790.54"/>
    </edge>
    <edge id="-57" from="56" to="41" priority="-1">
        <lane id="-57_0" index="0" speed="12.00" length="127.41" width="3.40" shape="1198.30,799.75 1071.90,783.80"/>
        <lane id="-57_1" index="1" speed="12.00" length="127.41" width="3.40" shape="1198.73,796.38 1072.32,780.42"/>
    </edge>
    <edge id="-60" from="47" to="45" priority="-1">
        <lane id="-60_0" index="0" speed="12.00" length="146.02" width="3.40" shape="1307.52,155.24 1164.84,186.27"/>
        <lane id="-60_1" index="1" speed="12.00" length="146.02" width="3.40" shape="1306.80,151.92 1164.12,182.95"/>
    </edge>
    <edge id="-613" from="472" to="488" priority="-1">
        <lane id="-613_0" index="0" speed="12.00" length="96.69" width="3.40" shape="379.45,864.24 441.59,938.32"/>
        <lane id="-613_1" index="1" speed="12.00" length="96.69" width="3.40" shape="376.85,866.43 438.98,940.51"/>
    </edge>
    <edge id="-615" from="614" to="488" priority="-1">
        <lane id="-615_0" index="0" speed="12.00" length="197.66" width="3.40" shape="233.40,945.35 431.00,950.63"/>
        <lane id="-615_1" index="1" speed="12.00" length="197.66" width="3.40" shape="233.31,948.75 430.91,954.02"/>
    </edge>
    <edge id="-623" from="622" to="492" priority="-1">
        <lane id="-623_0" index="0" speed="12.00" length="125.60" width="3.40" shape="492.27,1108.73 580.28,1198.33"/>
        <lane id="-623_1" index="1" speed="12.00" length="125.60" width="3.40" shape="489.84,1111.11 577.85,1200.71"/>
    </edge>
    <edge id="-627" from="626" to="492" priority="-1">
        <lane id="-627_0" index="0" speed="12.00" length="126.79" width="3.40" shape="649.56,1329.22 584.73,1220.26"/>
        <lane id="-627_1" index="1" speed="12.00" length="126.79" width="3.40" shape="652.49,1327.48 587.65,1218.53"/>
    </edge>
    <edge id="-639" from="509" to="507" priority="-1">
        <lane id="-639_0" index="0" speed="12.00" length="114.94" width="3.40" shape="898.83,1184.95 1013.14,1172.85"/>
        <lane id="-639_1" index="1" speed="12.00" length="114.94" width="3.40" shape="899.19,1188.33 1013.50,1176.23"/>
    </edge>
    <edge id="-64" from="63" to="45" priority="-1">
        <lane id="-64_0" index="0" speed="12.00" length="91.20" width="3.40" shape="1096.07,86.75 1143.00,164.95"/>
        <lane id="-64_1" index="1" speed="12.00" length="91.20" width="3.40" shape="1093.16,88.50 1140.09,166.70"/>
    </edge>
    <edge id="-640" from="327" to="507" priority="-1">
        <lane id="-640_0" index="0" speed="12.00" length="209.85" width="3.40" shape="1239.08,1105.69 1042.05,1177.90"/>
        <lane id="-640_1" index="1" speed="12.00" length="209.85" width="3.40" shape="1237.91,1102.49 1040.88,1174.71"/>
    </edge>
    <edge id="-642" from="641" to="509" priority="-1">
        <lane id="-642_0" index="0" speed="12.00" length="141.90" width="3.40" shape="861.88,1341.37 878.17,1200.41"/>
        <lane id="-642_1" index="1" speed="12.00" length="141.90" width="3.40" shape="865.26,1341.77 881.55,1200.80"/>
    </edge>
    <edge id="-645" from="644" to="614" priority="-1">
        <lane id="-645_0" index="0" speed="12.00" length="105.94" width="3.40" shape="129.94,869.21 212.31,935.84"/>
        <lane id="-645_1" index="1" speed="12.00" length="105.94" width="3.40" shape="127.80,871.86 210.17,938.48"/>
    </edge>
    <edge id="-651" from="650" to="614" priority="-1">
        <lane id="-651_0" index="0" speed="12.00" length="208.60" width="3.40" shape="251.55,727.00 228.75,934.36"/>
        <lane id="-651_1" index="1" speed="12.00" length="208.60" width="3.40" shape="248.17,726.63 225.37,933.99"/>
    </edge>
    <edge id="-675" from="674" to="614" priority="-1">
        <lane id="-675_0" index="0" speed="12.00" length="97.78" width="3.40" shape="135.14,1029.70 204.27,960.55"/>
        <lane id="-675_1" index="1" speed="12.00" length="97.78" width="3.40" shape="137.55,1032.10 206.68,962.95"/>
    </edge>
    <edge id="-679" from="678" to="614" priority="-1">
        <lane id="-679_0" index="0" speed="12.00" length="200.09" width="3.40" shape="222.77,1170.11 217.33,970.09"/>
        <lane id="-679_1" index="1" speed="12.00" length="200.09" width="3.40" shape="226.17,1170.01 220.72,969.99"/>
    </edge>
    <edge id="-681" from="680" to="622" priority="-1">
        <lane id="-681_0" index="0" speed="12.00" length="175.24" width="3.40" shape="342.63,1228.98 468.83,1107.39"/>
        <lane id="-681_1" index="1" speed="12.00" length="175.24" width="3.40" shape="344.99,1231.43 471.19,1109.84"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" speed="12.00" length="226.16" width="3.40" shape="1127.37,487.61 933.05,603.32"/>
        <lane id="-7_1" index="1" speed="12.00" length="226.16" width="3.40" shape="1125.63,484.69 931.31,600.40"/>
    </edge>
    <edge id="-729" from="728" to="622" priority="-1">
        <lane id="-729_0" index="0" speed="12.00" length="121.21" width="3.40" shape="593.57,1033.30 493.05,1101.04"/>
        <lane id="-729_1" index="1" speed="12.00" length="121.21" width="3.40" shape="591.67,1030.48 491.15,1098.22"/>
    </edge>
    <edge id="-835" from="834" to="304" priority="-1">
        <lane id="-835_0" index="0" speed="12.00" length="108.67" width="3.40" shape="1463.86,829.04 1407.71,736.00"/>
        <lane id="-835_1" index="1" speed="12.00" length="108.67" width="3.40" shape="1466.77,827.28 1410.62,734.24"/>
    </edge>
    <edge id="-846" from="834" to="333" priority="-1">
        <lane id="-846_0" index="0" speed="12.00" length="191.32" width="3.40" shape="1466.57,845.72 1297.94,936.10"/>
        <lane id="-846_1" index="1" speed="12.00" length="191.32" width="3.40" shape="1464.96,842.72 1296.33,933.10"/>
    </edge>
    <edge id="-855" from="854" to="641" priority="-1">
        <lane id="-855_0" index="0" speed="12.00" length="107.24" width="3.40" shape="896.48,1476.33 865.49,1373.67"/>
        <lane id="-855_1" index="1" speed="12.00" length="107.24" width="3.40" shape="899.74,1475.35 868.75,1372.69"/>
    </edge>
    <edge id="-856" from="626" to="641" priority="-1">
        <lane id="-856_0" index="0" speed="12.00" length="177.98" width="3.40" shape="673.05,1329.51 849.99,1348.80"/>
        <lane id="-856_1" index="1" speed="12.00" length="177.98" width="3.40" shape="672.69,1332.89 849.62,1352.18"/>
    </edge>
    <edge id="-866" from="865" to="641" priority="-1">
        <lane id="-866_0" index="0" speed="12.00" length="194.28" width="3.40" shape="733.17,1520.92 850.82,1366.31"/>
        <lane id="-866_1" index="1" speed="12.00" length="194.28" width="3.40" shape="735.87,1522.98 853.53,1368.37"/>
    </edge>
    <edge id="-874" from="873" to="641" priority="-1">
        <lane id="-874_0" index="0" speed="12.00" length="194.94" width="3.40" shape="1069.43,1311.64 879.92,1357.34"/>
        <lane id="-874_1" index="1" speed="12.00" length="194.94" width="3.40" shape="1068.64,1308.34 879.13,1354.04"/>
    </edge>
    <edge id="-875" from="650" to="472" priority="-1">
        <lane id="-875_0" index="0" speed="12.00" length="161.87" width="3.40" shape="262.51,719.72 364.12,845.73"/>
        <lane id="-875_1" index="1" speed="12.00" length="161.87" width="3.40" shape="259.86,721.85 361.47,847.86"/>
    </edge>
    <edge id="-879" from="680" to="678" priority="-1">
        <lane id="-879_0" index="0" speed="12.00" length="105.38" width="3.40" shape="336.22,1238.44 241.58,1192.09"/>
        <lane id="-879_1" index="1" speed="12.00" length="105.38" width="3.40" shape="337.71,1235.39 243.07,1189.04"/>
    </edge>
    <edge id="-88" from="87" to="45" priority="-1">
        <lane id="-88_0" index="0" speed="12.00" length="104.44" width="3.40" shape="1187.19,66.27 1159.06,166.85"/>
        <lane id="-88_1" index="1" speed="12.00" length="104.44" width="3.40" shape="1183.91,65.36 1155.78,165.94"/>
    </edge>
    <edge id="-881" from="880" to="678" priority="-1">
        <lane id="-881_0" index="0" speed="12.00" length="206.02" width="3.40" shape="263.15,1400.62 226.25,1197.93"/>
        <lane id="-881_1" index="1" speed="12.00" length="206.02" width="3.40" shape="266.49,1400.01 229.59,1197.32"/>
    </edge>
    <edge id="-889" from="888" to="678" priority="-1">
        <lane id="-889_0" index="0" speed="12.00" length="145.29" width="3.40" shape="73.55,1201.80 216.66,1176.67"/>
        <lane id="-889_1" index="1" speed="12.00" length="145.29" width="3.40" shape="74.14,1205.15 217.24,1180.02"/>
    </edge>
    <edge id="-94" from="93" to="45" priority="-1">
        <lane id="-94_0" index="0" speed="12.00" length="124.11" width="3.40" shape="1056.26,287.73 1135.67,192.35"/>
        <lane id="-94_1" index="1" speed="12.00" length="124.11" width="3.40" shape="1058.88,289.91 1138.28,194.53"/>
    </edge>
    <edge id="-97" from="56" to="54" priority="-1">
        <lane id="-97_0" index="0" speed="12.00" length="140.10" width="3.40" shape="1207.62,813.19 1108.39,912.09"/>
        <lane id="-97_1" index="1" speed="12.00" length="140.10" width="3.40" shape="1205.22,810.78 1105.99,909.68"/>
    </edge>
    <edge id="-99" from="98" to="54" priority="-1">
        <lane id="-99_0" index="0" speed="12.00" length="93.85" width="3.40" shape="1126.35,1016.92 1092.16,929.51"/>
        <lane id="-99_1" index="1" speed="12.00" length="93.85" width="3.40" shape="1129.52,1015.68 1095.33,928.28"/>
    </edge>
    <edge id="-994" from="993" to="834" priority="-1">
        <lane id="-994_0" index="0" speed="12.00" length="223.19" width="3.40" shape="1638.74,999.53 1476.94,845.79"/>
        <lane id="-994_1" index="1" speed="12.00" length="223.19" width="3.40" shape="1641.08,997.06 1479.28,843.33"/>
    </edge>
    <edge id="1007" from="865" to="626" priority="-1">
        <lane id="1007_0" index="0" speed="12.00" length="186.09" width="3.40" shape="720.61,1523.90 657.93,1348.68"/>
        <lane id="1007_1" index="1" speed="12.00" length="186.09" width="3.40" shape="723.81,1522.75 661.13,1347.53"/>
    </edge>
    <edge id="1012" from="674" to="888" priority="-1">
        <lane id="1012_0" index="0" speed="12.00" length="151.75" width="3.40" shape="126.37,1057.97 71.67,1199.52"/>
        <lane id="1012_1" index="1" speed="12.00" length="151.75" width="3.40" shape="123.19,1056.74 68.50,1198.29"/>
    </edge>
    <edge id="1013" from="674" to="644" priority="-1">
        <lane id="1013_0" index="0" speed="12.00" length="149.11" width="3.40" shape="119.01,1028.01 110.57,879.14"/>
        <lane id="1013_1" index="1" speed="12.00" length="149.11" width="3.40" shape="122.40,1027.81 113.97,878.94"/>
    </edge>
    <edge id="103" from="54" to="102" priority="-1">
        <lane id="103_0" index="0" speed="12.00" length="174.97" width="3.40" shape="1081.08,924.88 906.14,928.56"/>
        <lane id="103_1" index="1" speed="12.00" length="174.97" width="3.40" shape="1081.01,921.48 906.07,925.16"/>
    </edge>
    <edge id="1067" from="674" to="1066" priority="-1">
        <lane id="1067_0" index="0" speed="12.00" length="126.86" width="3.40" shape="108.42,1043.40 -2.48,981.79"/>
        <lane id="1067_1" index="1" speed="12.00" length="126.86" width="3.40" shape="110.07,1040.43 -0.83,978.81"/>
    </edge>
    <edge id="107" from="63" to="87" priority="-1">
        <lane id="107_0" index="0" speed="12.00" length="76.59" width="3.40" shape="1096.05,69.90 1169.69,48.87"/>
        <lane id="107_1" index="1" speed="12.00" length="76.59" width="3.40" shape="1096.98,73.17 1170.63,52.14"/>
    </edge>
    <edge id="109" from="87" to="47" priority="-1">
        <lane id="109_0" index="0" speed="12.00" length="136.15" width="3.40" shape="1200.68,52.91 1312.42,130.71"/>
        <lane id="109_1" index="1" speed="12.00" length="136.15" width="3.40" shape="1198.74,55.70 1310.48,133.50"/>
    </edge>
    <edge id="111" from="93" to="110" priority="-1">
        <lane id="111_0" index="0" speed="12.00" length="182.58" width="3.40" shape="1035.69,309.52 859.25,356.49"/>
        <lane id="111_1" index="1" speed="12.00" length="182.58" width="3.40" shape="1034.81,306.23 858.38,353.20"/>
    </edge>
    <edge id="125" from="93" to="124" priority="-1">
        <lane id="125_0" index="0" speed="12.00" length="134.50" width="3.40" shape="1037.71,292.22 939.89,199.90"/>
        <lane id="125_1" index="1" speed="12.00" length="134.50" width="3.40" shape="1040.04,289.75 942.22,197.43"/>
    </edge>
    <edge id="15" from="1" to="14" priority="-1">
        <lane id="15_0" index="0" speed="12.00" length="142.72" width="3.40" shape="923.31,620.58 888.64,759.04"/>
        <lane id="15_1" index="1" speed="12.00" length="142.72" width="3.40" shape="920.01,619.76 885.35,758.21"/>
    </edge>
    <edge id="17" from="4" to="14" priority="-1">
        <lane id="17_0" index="0" speed="12.00" length="162.81" width="3.40" shape="734.21,672.35 871.84,759.33"/>
        <lane id="17_1" index="1" speed="12.00" length="162.81" width="3.40" shape="732.39,675.23 870.02,762.20"/>
    </edge>
    <edge id="183" from="93" to="182" priority="-1">
        <lane id="183_0" index="0" speed="12.00" length="114.74" width="3.40" shape="1048.76,319.11 996.54,421.28"/>
        <lane id="183_1" index="1" speed="12.00" length="114.74" width="3.40" shape="1045.74,317.56 993.51,419.73"/>
    </edge>
    <edge id="20" from="6" to="19" priority="-1">
        <lane id="20_0" index="0" speed="12.00" length="137.58" width="3.40" shape="1140.50,462.41 1221.16,350.96"/>
        <lane id="20_1" index="1" speed="12.00" length="137.58" width="3.40" shape="1143.25,464.41 1223.92,352.95"/>
    </edge>
    <edge id="22" from="6" to="21" priority="-1">
        <lane id="22_0" index="0" speed="12.00" length="211.31" width="3.40" shape="1153.11,476.37 1351.69,548.59"/>
        <lane id="22_1" index="1" speed="12.00" length="211.31" width="3.40" shape="1151.95,479.57 1350.53,551.79"/>
    </edge>
    <edge id="291" from="102" to="290" priority="-1">
        <lane id="291_0" index="0" speed="12.00" length="146.79" width="3.40" shape="883.33,922.06 748.39,864.27"/>
        <lane id="291_1" index="1" speed="12.00" length="146.79" width="3.40" shape="884.67,918.93 749.73,861.14"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="12.00" length="114.34" width="3.40" shape="908.48,596.35 831.23,512.06"/>
        <lane id="3_1" index="1" speed="12.00" length="114.34" width="3.40" shape="910.99,594.06 833.74,509.77"/>
    </edge>
    <edge id="303" from="102" to="302" priority="-1">
        <lane id="303_0" index="0" speed="12.00" length="182.42" width="3.40" shape="890.25,937.12 744.05,1046.22"/>
        <lane id="303_1" index="1" speed="12.00" length="182.42" width="3.40" shape="888.21,934.40 742.01,1043.50"/>
    </edge>
    <edge id="305" from="56" to="304" priority="-1">
        <lane id="305_0" index="0" speed="12.00" length="193.09" width="3.40" shape="1220.30,790.25 1402.27,725.66"/>
        <lane id="305_1" index="1" speed="12.00" length="193.09" width="3.40" shape="1221.43,793.45 1403.41,728.87"/>
    </edge>
    <edge id="307" from="4" to="290" priority="-1">
        <lane id="307_0" index="0" speed="12.00" length="158.27" width="3.40" shape="722.76,684.14 741.43,841.30"/>
        <lane id="307_1" index="1" speed="12.00" length="158.27" width="3.40" shape="719.39,684.54 738.05,841.70"/>
    </edge>
    <edge id="309" from="63" to="124" priority="-1">
        <lane id="309_0" index="0" speed="12.00" length="161.64" width="3.40" shape="1078.00,89.74 946.95,184.36"/>
        <lane id="309_1" index="1" speed="12.00" length="161.64" width="3.40" shape="1076.01,86.98 944.96,181.61"/>
    </edge>
    <edge id="319" from="63" to="318" priority="-1">
        <lane id="319_0" index="0" speed="12.00" length="104.46" width="3.40" shape="1072.45,73.81 994.94,3.78"/>
        <lane id="319_1" index="1" speed="12.00" length="104.46" width="3.40" shape="1074.73,71.28 997.22,1.26"/>
    </edge>
    <edge id="320" from="110" to="124" priority="-1">
        <lane id="320_0" index="0" speed="12.00" length="162.82" width="3.40" shape="845.74,339.31 923.45,196.23"/>
        <lane id="320_1" index="1" speed="12.00" length="162.82" width="3.40" shape="848.72,340.93 926.43,197.85"/>
    </edge>
    <edge id="323" from="182" to="2" priority="-1">
        <lane id="323_0" index="0" speed="12.00" length="169.96" width="3.40" shape="991.26,426.50 839.24,502.50"/>
        <lane id="323_1" index="1" speed="12.00" length="169.96" width="3.40" shape="989.74,423.46 837.72,499.46"/>
    </edge>
    <edge id="328" from="98" to="327" priority="-1">
        <lane id="328_0" index="0" speed="12.00" length="105.14" width="3.40" shape="1151.25,1029.83 1241.16,1084.34"/>
        <lane id="328_1" index="1" speed="12.00" length="105.14" width="3.40" shape="1149.49,1032.74 1239.39,1087.24"/>
    </edge>
    <edge id="334" from="98" to="333" priority="-1">
        <lane id="334_0" index="0" speed="12.00" length="170.33" width="3.40" shape="1146.10,1014.02 1292.72,927.34"/>
        <lane id="334_1" index="1" speed="12.00" length="170.33" width="3.40" shape="1147.83,1016.95 1294.45,930.26"/>
    </edge>
    <edge id="340" from="98" to="339" priority="-1">
        <lane id="340_0" index="0" speed="12.00" length="186.44" width="3.40" shape="1125.43,1034.08 944.87,1080.51"/>
        <lane id="340_1" index="1" speed="12.00" length="186.44" width="3.40" shape="1124.59,1030.78 944.03,1077.22"/>
    </edge>
    <edge id="341" from="290" to="302" priority="-1">
        <lane id="341_0" index="0" speed="12.00" length="167.13" width="3.40" shape="742.11,868.15 732.26,1034.98"/>
        <lane id="341_1" index="1" speed="12.00" length="167.13" width="3.40" shape="738.72,867.95 728.87,1034.78"/>
    </edge>
    <edge id="357" from="290" to="356" priority="-1">
        <lane id="357_0" index="0" speed="12.00" length="202.55" width="3.40" shape="725.04,858.17 523.30,840.11"/>
        <lane id="357_1" index="1" speed="12.00" length="202.55" width="3.40" shape="725.34,854.78 523.60,836.72"/>
    </edge>
    <edge id="36" from="6" to="35" priority="-1">
        <lane id="36_0" index="0" speed="12.00" length="172.58" width="3.40" shape="1144.15,490.38 1167.82,661.33"/>
        <lane id="36_1" index="1" speed="12.00" length="172.58" width="3.40" shape="1140.78,490.85 1164.45,661.80"/>
    </edge>
    <edge id="42" from="14" to="41" priority="-1">
        <lane id="42_0" index="0" speed="12.00" length="152.11" width="3.40" shape="893.03,766.10 1045.06,771.00"/>
        <lane id="42_1" index="1" speed="12.00" length="152.11" width="3.40" shape="892.92,769.50 1044.96,774.39"/>
    </edge>
    <edge id="46" from="19" to="45" priority="-1">
        <lane id="46_0" index="0" speed="12.00" length="149.59" width="3.40" shape="1217.47,333.57 1150.68,199.71"/>
        <lane id="46_1" index="1" speed="12.00" length="149.59" width="3.40" shape="1220.51,332.05 1153.73,198.19"/>
    </edge>
    <edge id="473" from="356" to="472" priority="-1">
        <lane id="473_0" index="0" speed="12.00" length="117.99" width="3.40" shape="498.79,841.70 381.92,857.86"/>
        <lane id="473_1" index="1" speed="12.00" length="117.99" width="3.40" shape="498.33,838.33 381.45,854.49"/>
    </edge>
    <edge id="48" from="19" to="47" priority="-1">
        <lane id="48_0" index="0" speed="12.00" length="186.99" width="3.40" shape="1233.15,328.95 1313.33,160.02"/>
        <lane id="48_1" index="1" speed="12.00" length="186.99" width="3.40" shape="1236.23,330.41 1316.40,161.48"/>
    </edge>
    <edge id="489" from="356" to="488" priority="-1">
        <lane id="489_0" index="0" speed="12.00" length="106.95" width="3.40" shape="511.59,851.98 461.09,946.26"/>
        <lane id="489_1" index="1" speed="12.00" length="106.95" width="3.40" shape="508.59,850.38 458.09,944.65"/>
    </edge>
    <edge id="493" from="302" to="492" priority="-1">
        <lane id="493_0" index="0" speed="12.00" length="193.53" width="3.40" shape="725.57,1061.43 595.81,1205.00"/>
        <lane id="493_1" index="1" speed="12.00" length="193.53" width="3.40" shape="723.05,1059.15 593.28,1202.72"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" speed="12.00" length="181.16" width="3.40" shape="908.41,613.35 735.07,665.99"/>
        <lane id="5_1" index="1" speed="12.00" length="181.16" width="3.40" shape="907.42,610.10 734.08,662.74"/>
    </edge>
    <edge id="50" from="19" to="49" priority="-1">
        <lane id="50_0" index="0" speed="12.00" length="103.12" width="3.40" shape="1244.51,342.90 1347.54,347.43"/>
        <lane id="50_1" index="1" speed="12.00" length="103.12" width="3.40" shape="1244.37,346.30 1347.39,350.83"/>
    </edge>
    <edge id="508" from="339" to="507" priority="-1">
        <lane id="508_0" index="0" speed="12.00" length="106.84" width="3.40" shape="943.22,1087.11 1022.02,1159.26"/>
        <lane id="508_1" index="1" speed="12.00" length="106.84" width="3.40" shape="940.93,1089.62 1019.73,1161.77"/>
    </edge>
    <edge id="51" from="21" to="35" priority="-1">
        <lane id="51_0" index="0" speed="12.00" length="201.00" width="3.40" shape="1353.83,573.46 1179.44,673.39"/>
        <lane id="51_1" index="1" speed="12.00" length="201.00" width="3.40" shape="1352.14,570.51 1177.75,670.44"/>
    </edge>
    <edge id="510" from="339" to="509" priority="-1">
        <lane id="510_0" index="0" speed="12.00" length="90.90" width="3.40" shape="927.30,1094.55 894.53,1179.34"/>
        <lane id="510_1" index="1" speed="12.00" length="90.90" width="3.40" shape="924.13,1093.33 891.36,1178.11"/>
    </edge>
    <edge id="52" from="21" to="49" priority="-1">
        <lane id="52_0" index="0" speed="12.00" length="186.92" width="3.40" shape="1361.41,545.69 1348.71,359.20"/>
        <lane id="52_1" index="1" speed="12.00" length="186.92" width="3.40" shape="1364.80,545.46 1352.10,358.97"/>
    </edge>
    <edge id="53" from="35" to="41" priority="-1">
        <lane id="53_0" index="0" speed="12.00" length="123.16" width="3.40" shape="1162.50,684.84 1071.24,767.54"/>
        <lane id="53_1" index="1" speed="12.00" length="123.16" width="3.40" shape="1160.21,682.32 1068.96,765.02"/>
    </edge>
    <edge id="55" from="41" to="54" priority="-1">
        <lane id="55_0" index="0" speed="12.00" length="118.72" width="3.40" shape="1062.62,788.72 1094.45,903.09"/>
        <lane id="55_1" index="1" speed="12.00" length="118.72" width="3.40" shape="1059.34,789.63 1091.17,904.00"/>
    </edge>
    <edge id="57" from="41" to="56" priority="-1">
        <lane id="57_0" index="0" speed="12.00" length="127.41" width="3.40" shape="1073.17,773.68 1199.58,789.63"/>
        <lane id="57_1" index="1" speed="12.00" length="127.41" width="3.40" shape="1072.75,777.05 1199.15,793.00"/>
    </edge>
    <edge id="60" from="45" to="47" priority="-1">
        <lane id="60_0" index="0" speed="12.00" length="146.02" width="3.40" shape="1162.67,176.31 1305.35,145.27"/>
        <lane id="60_1" index="1" speed="12.00" length="146.02" width="3.40" shape="1163.40,179.63 1306.08,148.59"/>
    </edge>
    <edge id="613" from="488" to="472" priority="-1">
        <lane id="613_0" index="0" speed="12.00" length="96.69" width="3.40" shape="433.77,944.88 371.64,870.80"/>
        <lane id="613_1" index="1" speed="12.00" length="96.69" width="3.40" shape="436.38,942.69 374.25,868.61"/>
    </edge>
    <edge id="615" from="488" to="614" priority="-1">
        <lane id="615_0" index="0" speed="12.00" length="197.66" width="3.40" shape="430.73,960.82 233.13,955.55"/>
        <lane id="615_1" index="1" speed="12.00" length="197.66" width="3.40" shape="430.82,957.42 233.22,952.15"/>
    </edge>
    <edge id="623" from="492" to="622" priority="-1">
        <lane id="623_0" index="0" speed="12.00" length="125.60" width="3.40" shape="573.00,1205.48 484.99,1115.87"/>
        <lane id="623_1" index="1" speed="12.00" length="125.60" width="3.40" shape="575.43,1203.10 487.42,1113.49"/>
    </edge>
    <edge id="627" from="492" to="626" priority="-1">
        <lane id="627_0" index="0" speed="12.00" length="126.79" width="3.40" shape="593.50,1215.05 658.33,1324.00"/>
        <lane id="627_1" index="1" speed="12.00" length="126.79" width="3.40" shape="590.57,1216.79 655.41,1325.74"/>
    </edge>
    <edge id="639" from="507" to="509" priority="-1">
        <lane id="639_0" index="0" speed="12.00" length="114.94" width="3.40" shape="1014.21,1182.99 899.91,1195.09"/>
        <lane id="639_1" index="1" speed="12.00" length="114.94" width="3.40" shape="1013.86,1179.61 899.55,1191.71"/>
    </edge>
    <edge id="64" from="45" to="63" priority="-1">
        <lane id="64_0" index="0" speed="12.00" length="91.20" width="3.40" shape="1134.26,170.19 1087.33,92.00"/>
        <lane id="64_1" index="1" speed="12.00" length="91.20" width="3.40" shape="1137.17,168.45 1090.24,90.25"/>
    </edge>
    <edge id="640" from="507" to="327" priority="-1">
        <lane id="640_0" index="0" speed="12.00" length="209.85" width="3.40" shape="1038.54,1168.32 1235.57,1096.11"/>
        <lane id="640_1" index="1" speed="12.00" length="209.85" width="3.40" shape="1039.71,1171.52 1236.74,1099.30"/>
    </edge>
    <edge id="642" from="509" to="641" priority="-1">
        <lane id="642_0" index="0" speed="12.00" length="141.90" width="3.40" shape="888.30,1201.58 872.01,1342.55"/>
        <lane id="642_1" index="1" speed="12.00" length="141.90" width="3.40" shape="884.92,1201.19 868.64,1342.16"/>
    </edge>
    <edge id="645" from="614" to="644" priority="-1">
        <lane id="645_0" index="0" speed="12.00" length="105.94" width="3.40" shape="205.89,943.77 123.52,877.14"/>
        <lane id="645_1" index="1" speed="12.00" length="105.94" width="3.40" shape="208.03,941.13 125.66,874.50"/>
    </edge>
    <edge id="651" from="614" to="650" priority="-1">
        <lane id="651_0" index="0" speed="12.00" length="208.60" width="3.40" shape="218.61,933.24 241.42,725.89"/>
        <lane id="651_1" index="1" speed="12.00" length="208.60" width="3.40" shape="221.99,933.61 244.79,726.26"/>
    </edge>
    <edge id="675" from="614" to="674" priority="-1">
        <lane id="675_0" index="0" speed="12.00" length="97.78" width="3.40" shape="211.49,967.76 142.36,1036.91"/>
        <lane id="675_1" index="1" speed="12.00" length="97.78" width="3.40" shape="209.08,965.36 139.95,1034.51"/>
    </edge>
    <edge id="679" from="614" to="678" priority="-1">
        <lane id="679_0" index="0" speed="12.00" length="200.09" width="3.40" shape="227.52,969.81 232.96,1169.83"/>
        <lane id="679_1" index="1" speed="12.00" length="200.09" width="3.40" shape="224.12,969.90 229.57,1169.92"/>
    </edge>
    <edge id="681" from="622" to="680" priority="-1">
        <lane id="681_0" index="0" speed="12.00" length="175.24" width="3.40" shape="475.90,1114.73 349.71,1236.32"/>
        <lane id="681_1" index="1" speed="12.00" length="175.24" width="3.40" shape="473.55,1112.29 347.35,1233.87"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" speed="12.00" length="226.16" width="3.40" shape="927.83,594.56 1122.15,478.85"/>
        <lane id="7_1" index="1" speed="12.00" length="226.16" width="3.40" shape="929.57,597.48 1123.89,481.77"/>
    </edge>
    <edge id="729" from="622" to="728" priority="-1">
        <lane id="729_0" index="0" speed="12.00" length="121.21" width="3.40" shape="487.35,1092.58 587.87,1024.84"/>
        <lane id="729_1" index="1" speed="12.00" length="121.21" width="3.40" shape="489.25,1095.40 589.77,1027.66"/>
    </edge>
    <edge id="835" from="304" to="834" priority="-1">
        <lane id="835_0" index="0" speed="12.00" length="108.67" width="3.40" shape="1416.44,730.73 1472.59,823.76"/>
        <lane id="835_1" index="1" speed="12.00" length="108.67" width="3.40" shape="1413.53,732.49 1469.68,825.52"/>
    </edge>
    <edge id="846" from="333" to="834" priority="-1">
        <lane id="846_0" index="0" speed="12.00" length="191.32" width="3.40" shape="1293.12,927.11 1461.75,836.73"/>
        <lane id="846_1" index="1" speed="12.00" length="191.32" width="3.40" shape="1294.73,930.11 1463.36,839.72"/>
    </edge>
    <edge id="855" from="641" to="854" priority="-1">
        <lane id="855_0" index="0" speed="12.00" length="107.24" width="3.40" shape="875.26,1370.72 906.25,1473.39"/>
        <lane id="855_1" index="1" speed="12.00" length="107.24" width="3.40" shape="872.00,1371.70 902.99,1474.37"/>
    </edge>
    <edge id="856" from="641" to="626" priority="-1">
        <lane id="856_0" index="0" speed="12.00" length="177.98" width="3.40" shape="848.88,1358.94 671.95,1339.65"/>
        <lane id="856_1" index="1" speed="12.00" length="177.98" width="3.40" shape="849.25,1355.56 672.32,1336.27"/>
    </edge>
    <edge id="866" from="641" to="865" priority="-1">
        <lane id="866_0" index="0" speed="12.00" length="194.28" width="3.40" shape="858.94,1372.49 741.28,1527.09"/>
        <lane id="866_1" index="1" speed="12.00" length="194.28" width="3.40" shape="856.23,1370.43 738.58,1525.03"/>
    </edge>
    <edge id="874" from="641" to="873" priority="-1">
        <lane id="874_0" index="0" speed="12.00" length="194.94" width="3.40" shape="877.53,1347.43 1067.04,1301.72"/>
        <lane id="874_1" index="1" speed="12.00" length="194.94" width="3.40" shape="878.33,1350.73 1067.84,1305.03"/>
    </edge>
    <edge id="875" from="472" to="650" priority="-1">
        <lane id="875_0" index="0" speed="12.00" length="161.87" width="3.40" shape="356.18,852.13 254.57,726.12"/>
        <lane id="875_1" index="1" speed="12.00" length="161.87" width="3.40" shape="358.83,849.99 257.21,723.99"/>
    </edge>
    <edge id="879" from="678" to="680" priority="-1">
        <lane id="879_0" index="0" speed="12.00" length="105.38" width="3.40" shape="246.06,1182.93 340.70,1229.28"/>
        <lane id="879_1" index="1" speed="12.00" length="105.38" width="3.40" shape="244.57,1185.99 339.21,1232.33"/>
    </edge>
    <edge id="88" from="45" to="87" priority="-1">
        <lane id="88_0" index="0" speed="12.00" length="104.44" width="3.40" shape="1149.23,164.11 1177.37,63.53"/>
        <lane id="88_1" index="1" speed="12.00" length="104.44" width="3.40" shape="1152.51,165.02 1180.64,64.44"/>
    </edge>
    <edge id="881" from="678" to="880" priority="-1">
        <lane id="881_0" index="0" speed="12.00" length="206.02" width="3.40" shape="236.28,1196.10 273.18,1398.79"/>
        <lane id="881_1" index="1" speed="12.00" length="206.02" width="3.40" shape="232.94,1196.71 269.84,1399.40"/>
    </edge>
    <edge id="889" from="678" to="888" priority="-1">
        <lane id="889_0" index="0" speed="12.00" length="145.29" width="3.40" shape="218.42,1186.72 75.32,1211.85"/>
        <lane id="889_1" index="1" speed="12.00" length="145.29" width="3.40" shape="217.83,1183.37 74.73,1208.50"/>
    </edge>
    <edge id="94" from="45" to="93" priority="-1">
        <lane id="94_0" index="0" speed="12.00" length="124.11" width="3.40" shape="1143.51,198.88 1064.10,294.26"/>
        <lane id="94_1" index="1" speed="12.00" length="124.11" width="3.40" shape="1140.90,196.70 1061.49,292.08"/>
    </edge>
    <edge id="97" from="54" to="56" priority="-1">
        <lane id="97_0" index="0" speed="12.00" length="140.10" width="3.40" shape="1101.19,904.87 1200.42,805.96"/>
        <lane id="97_1" index="1" speed="12.00" length="140.10" width="3.40" shape="1103.59,907.28 1202.82,808.37"/>
    </edge>
    <edge id="99" from="54" to="98" priority="-1">
        <lane id="99_0" index="0" speed="12.00" length="93.85" width="3.40" shape="1101.66,925.80 1135.85,1013.20"/>
        <lane id="99_1" index="1" speed="12.00" length="93.85" width="3.40" shape="1098.49,927.04 1132.69,1014.44"/>
    </edge>
    <edge id="994" from="834" to="993" priority="-1">
        <lane id="994_0" index="0" speed="12.00" length="223.19" width="3.40" shape="1483.97,838.40 1645.76,992.13"/>
        <lane id="994_1" index="1" speed="12.00" length="223.19" width="3.40" shape="1481.63,840.86 1643.42,994.60"/>
    </edge>

    <junction id="1" type="priority" x="922.25" y="603.82" incLanes="-7_0 -7_1 -3_0 -3_1 -5_0 -5_1 -15_0 -15_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_16_0 :1_4_0 :1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_9_1 :1_17_0 :1_12_0 :1_13_0 :1_13_1 :1_15_0" shape="933.91,604.78 926.96,593.10 924.35,593.48 922.81,592.93 921.12,591.88 919.27,590.34 917.26,588.31 907.23,597.50 908.18,599.31 908.01,600.09 907.42,600.79 906.40,601.42 904.95,601.96 908.91,614.98 910.92,614.76 911.53,615.07 911.88,615.67 911.95,616.54 911.76,617.69 924.95,621.00 926.09,617.00 927.37,613.51 928.79,610.55 930.36,608.11 932.07,606.19">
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
    <junction id="102" type="priority" x="899.86" y="923.59" incLanes="103_0 103_1 -291_0 -291_1 -303_0 -303_1" intLanes=":102_0_0 :102_1_0 :102_1_1 :102_3_0 :102_3_1 :102_9_0 :102_6_0 :102_7_0 :102_7_1" shape="906.18,930.26 905.89,916.66 901.92,916.57 899.01,916.13 896.67,915.34 894.39,914.23 891.67,912.82 888.01,911.12 882.66,923.62 884.35,924.76 884.62,925.40 884.50,926.08 884.01,926.81 883.13,927.59 891.26,938.49 894.15,936.12 896.27,934.13 898.09,932.53 900.04,931.34 902.59,930.57">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="110000000" cont="0"/>
        <request index="4" response="000000000" foes="110000000" cont="0"/>
        <request index="5" response="000000110" foes="110000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000111110" foes="000111110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="1066" type="dead_end" x="0.00" y="977.33" incLanes="1067_0 1067_1" intLanes="" shape="0.00,977.33 -3.30,983.27 0.00,977.33"/>
    <junction id="110" type="priority" x="842.68" y="355.62" incLanes="111_0 111_1 -320_0 -320_1" intLanes=":110_0_0 :110_0_1 :110_2_0 :110_2_1" shape="859.69,358.13 856.19,344.99 844.24,338.50 840.48,346.76 839.26,353.02 840.56,357.29 844.41,359.56 850.78,359.84">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="124" type="priority" x="934.05" y="187.38" incLanes="125_0 125_1 309_0 309_1 320_0 320_1" intLanes=":124_0_0 :124_1_0 :124_2_0 :124_3_0 :124_3_1 :124_5_0 :124_5_1 :124_8_0" shape="938.72,201.14 948.06,191.25 946.55,189.23 946.35,188.29 946.52,187.39 947.05,186.55 947.95,185.74 939.98,174.72 935.24,178.20 931.82,180.97 929.25,183.56 927.07,186.48 924.79,190.25 921.95,195.42 933.90,201.91 935.29,200.26 936.06,199.96 936.89,200.01 937.78,200.40">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="14" type="priority" x="880.44" y="770.80" incLanes="-42_0 -42_1 15_0 15_1 17_0 17_1" intLanes=":14_0_0 :14_0_1 :14_8_0 :14_3_0 :14_4_0 :14_5_0 :14_6_0 :14_6_1" shape="892.65,777.99 893.08,764.40 891.00,763.79 890.39,763.10 890.07,762.14 890.04,760.93 890.29,759.45 877.10,756.15 876.19,758.06 875.53,758.52 874.73,758.65 873.81,758.43 872.75,757.89 865.48,769.39 870.69,772.63 874.71,774.90 878.24,776.37 881.95,777.25 886.53,777.72">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="182" type="priority" x="990.98" y="420.94" incLanes="183_0 183_1 -323_0 -323_1" intLanes=":182_0_0 :182_0_1 :182_2_0 :182_2_1" shape="998.05,422.05 985.94,415.86 992.02,428.03 994.84,426.47 995.74,425.74 996.47,424.86 997.20,423.67">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="19" type="priority" x="1230.06" y="347.37" incLanes="-50_0 -50_1 -48_0 -48_1 -46_0 -46_1 20_0 20_1" intLanes=":19_0_0 :19_1_0 :19_1_1 :19_3_0 :19_4_0 :19_5_0 :19_5_1 :19_16_0 :19_8_0 :19_9_0 :19_9_1 :19_11_0 :19_12_0 :19_13_0 :19_13_1 :19_17_0" shape="1243.99,354.79 1244.59,341.21 1242.74,340.33 1242.42,339.33 1242.51,337.95 1243.00,336.19 1243.90,334.05 1231.62,328.22 1230.47,329.83 1229.88,330.04 1229.30,329.84 1228.71,329.25 1228.12,328.26 1215.95,334.33 1217.77,338.21 1219.12,341.58 1220.00,344.44 1220.40,346.79 1220.33,348.63 1219.79,349.96 1230.80,357.94 1233.43,355.98 1235.41,355.35 1237.83,354.94 1240.69,354.75">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="2" type="priority" x="828.90" y="501.97" incLanes="3_0 3_1 323_0 323_1" intLanes=":2_0_0 :2_0_1 :2_2_0 :2_2_1" shape="829.98,513.21 840.00,504.02 833.92,491.86 829.33,494.69 826.32,497.81 824.87,501.23 825.00,504.93 826.70,508.93">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="21" type="priority" x="1367.48" y="559.76" incLanes="-52_0 -52_1 22_0 22_1 -51_0 -51_1" intLanes=":21_0_0 :21_0_1 :21_8_0 :21_3_0 :21_4_0 :21_5_0 :21_6_0 :21_6_1" shape="1373.28,544.89 1359.71,545.81 1359.01,547.72 1357.99,548.10 1356.53,548.11 1354.62,547.74 1352.27,547.00 1347.63,559.78 1349.33,560.76 1349.58,561.30 1349.42,561.88 1348.87,562.49 1347.91,563.13 1354.68,574.93 1360.71,570.94 1365.58,566.53 1369.26,561.73 1371.78,556.52 1373.12,550.90">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="290" type="priority" x="737.82" y="854.20" incLanes="291_0 291_1 307_0 307_1 -357_0 -357_1 -341_0 -341_1" intLanes=":290_0_0 :290_1_0 :290_1_1 :290_3_0 :290_4_0 :290_5_0 :290_5_1 :290_16_0 :290_8_0 :290_9_0 :290_9_1 :290_11_0 :290_12_0 :290_13_0 :290_13_1 :290_17_0" shape="747.72,865.83 753.07,853.33 750.31,851.92 747.98,850.26 746.10,848.35 744.67,846.19 743.67,843.77 743.12,841.10 729.61,842.70 729.43,844.87 728.97,845.59 728.26,846.08 727.30,846.32 726.10,846.32 724.89,859.86 728.04,860.94 729.10,862.02 729.82,863.46 730.20,865.27 730.23,867.45 743.81,868.25 744.35,866.21 744.90,865.65 745.65,865.40 746.59,865.46">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="302" type="priority" x="726.07" y="1053.27" incLanes="303_0 303_1 341_0 341_1 -493_0 -493_1" intLanes=":302_0_0 :302_0_1 :302_9_0 :302_3_0 :302_4_0 :302_4_1 :302_6_0 :302_7_0 :302_7_1" shape="745.06,1047.58 736.93,1036.69 735.17,1037.57 734.58,1037.48 734.18,1037.04 733.98,1036.24 733.96,1035.08 720.38,1034.28 720.37,1038.58 720.64,1041.97 720.80,1044.80 720.47,1047.43 719.24,1050.19 716.74,1053.45 726.83,1062.57 730.27,1058.91 732.97,1056.36 735.37,1054.44 737.89,1052.66 740.98,1050.54">
        <request index="0" response="000000000" foes="000110000" cont="0"/>
        <request index="1" response="000000000" foes="000110000" cont="0"/>
        <request index="2" response="110000000" foes="110110000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000111" foes="110000111" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="304" type="priority" x="1409.20" y="728.61" incLanes="-835_0 -835_1 305_0 305_1" intLanes=":304_0_0 :304_0_1 :304_2_0 :304_2_1" shape="1406.25,736.88 1417.89,729.85 1415.85,727.05 1413.55,724.98 1410.98,723.65 1408.15,723.05 1405.06,723.19 1401.70,724.06">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="318" type="dead_end" x="998.36" y="0.00" incLanes="319_0 319_1" intLanes="" shape="998.36,0.00 993.80,5.05 998.36,-0.00"/>
    <junction id="327" type="priority" x="1250.61" y="1096.03" incLanes="328_0 328_1 640_0 640_1" intLanes=":327_0_0 :327_0_1 :327_2_0 :327_2_1" shape="1242.04,1082.88 1234.99,1094.51 1239.67,1107.28 1247.11,1103.90 1251.73,1100.24 1253.54,1096.32 1252.52,1092.11 1248.69,1087.63">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="333" type="priority" x="1295.42" y="931.66" incLanes="-846_0 -846_1 334_0 334_1" intLanes=":333_0_0 :333_0_1 :333_2_0 :333_2_1" shape="1298.74,937.60 1292.32,925.61 1291.85,925.87 1298.78,937.58">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="339" type="priority" x="927.57" y="1079.69" incLanes="-508_0 -508_1 340_0 340_1 -510_0 -510_1" intLanes=":339_0_0 :339_1_0 :339_2_0 :339_3_0 :339_3_1 :339_5_0 :339_5_1 :339_8_0" shape="935.19,1095.88 944.37,1085.85 943.16,1084.24 943.13,1083.58 943.47,1083.01 944.19,1082.54 945.30,1082.16 941.91,1068.99 935.80,1070.96 930.42,1073.57 925.77,1076.80 921.85,1080.66 918.66,1085.15 916.20,1090.26 928.88,1095.16 930.23,1093.59 931.18,1093.48 932.33,1093.83 933.66,1094.63">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="35" type="priority" x="1164.70" y="675.96" incLanes="51_0 51_1 36_0 36_1 -53_0 -53_1" intLanes=":35_0_0 :35_0_1 :35_8_0 :35_3_0 :35_4_0 :35_5_0 :35_6_0 :35_6_1" shape="1180.29,674.87 1173.52,663.07 1171.53,663.73 1170.78,663.57 1170.20,663.08 1169.77,662.25 1169.50,661.10 1156.03,662.96 1156.39,666.21 1156.50,669.02 1156.37,671.41 1155.99,673.38 1155.37,674.91 1154.51,676.02 1163.64,686.10 1166.85,683.27 1169.33,681.30 1171.49,679.83 1173.75,678.50 1176.54,676.97">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="356" type="priority" x="515.29" y="834.27" incLanes="357_0 357_1 -473_0 -473_1 -489_0 -489_1" intLanes=":356_0_0 :356_1_0 :356_1_1 :356_3_0 :356_3_1 :356_8_0 :356_6_0 :356_7_0" shape="523.15,841.80 524.36,828.26 518.57,827.83 514.28,827.73 510.73,827.93 507.20,828.39 502.92,829.06 497.16,829.91 499.03,843.39 501.02,843.47 501.53,843.86 501.71,844.47 501.57,845.30 501.10,846.36 513.09,852.79 515.05,849.33 516.90,846.53 518.64,844.37 520.26,842.86 521.76,842.01">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="715.54" y="666.59" incLanes="-307_0 -307_1 -17_0 -17_1 5_0 5_1" intLanes=":4_0_0 :4_0_1 :4_8_0 :4_3_0 :4_4_0 :4_5_0 :4_6_0 :4_6_1" shape="710.95,685.54 724.45,683.94 724.62,682.00 725.07,681.57 725.75,681.50 726.68,681.78 727.85,682.41 735.12,670.92 733.66,669.60 733.54,669.02 733.81,668.50 734.49,668.03 735.56,667.62 731.61,654.60 724.51,657.45 718.87,661.21 714.70,665.91 711.99,671.53 710.73,678.07">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="41" type="priority" x="1053.89" y="776.38" incLanes="-55_0 -55_1 -57_0 -57_1 53_0 53_1 42_0 42_1" intLanes=":41_0_0 :41_1_0 :41_1_1 :41_3_0 :41_4_0 :41_5_0 :41_5_1 :41_16_0 :41_8_0 :41_9_0 :41_9_1 :41_11_0 :41_12_0 :41_13_0 :41_13_1 :41_17_0" shape="1051.15,791.91 1064.26,788.26 1064.60,786.24 1065.58,785.64 1067.08,785.31 1069.12,785.26 1071.68,785.48 1073.39,771.99 1071.51,771.41 1071.15,770.94 1071.18,770.35 1071.59,769.64 1072.38,768.80 1063.25,758.72 1059.94,761.98 1057.42,764.67 1055.20,766.78 1052.75,768.27 1049.56,769.12 1045.12,769.30 1044.68,782.89 1047.18,783.95 1048.30,785.21 1049.34,786.96 1050.29,789.19">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="45" type="priority" x="1148.81" y="184.54" incLanes="46_0 46_1 -60_0 -60_1 -88_0 -88_1 -64_0 -64_1 -94_0 -94_1" intLanes=":45_0_0 :45_1_0 :45_1_1 :45_25_0 :45_26_0 :45_5_0 :45_6_0 :45_7_0 :45_7_1 :45_9_0 :45_10_0 :45_11_0 :45_12_0 :45_12_1 :45_14_0 :45_15_0 :45_16_0 :45_17_0 :45_17_1 :45_27_0 :45_20_0 :45_21_0 :45_21_1 :45_23_0 :45_24_0" shape="1149.16,200.47 1161.33,194.40 1160.64,191.43 1161.03,190.25 1161.93,189.27 1163.32,188.50 1165.20,187.93 1162.31,174.64 1160.40,174.21 1159.95,173.24 1159.86,171.76 1160.10,169.79 1160.69,167.31 1147.60,163.65 1146.77,165.41 1146.27,165.68 1145.72,165.55 1145.12,165.01 1144.46,164.07 1132.80,171.07 1134.98,175.19 1136.39,179.02 1137.04,182.53 1136.92,185.75 1136.03,188.66 1134.37,191.27 1144.82,199.97 1146.44,198.66 1147.18,198.56 1147.89,198.82 1148.55,199.46">
        <request index="0"  response="0000000000000000000000000" foes="0000000000011000001000000" cont="0"/>
        <request index="1"  response="0000000000000000000000000" foes="1111110000111000111000000" cont="0"/>
        <request index="2"  response="0000000000000000000000000" foes="1111110000111000111000000" cont="0"/>
        <request index="3"  response="0000001110000000000000000" foes="1111001110111001111000000" cont="1"/>
        <request index="4"  response="0000001100000000000000000" foes="1100001100000101111000000" cont="1"/>
        <request index="5"  response="0000001100000000000000000" foes="0000001100000100000000000" cont="0"/>
        <request index="6"  response="0000001100000000000011111" foes="1000001100011100000011111" cont="0"/>
        <request index="7"  response="0111111100011000000011110" foes="0111111100111100000011110" cont="0"/>
        <request index="8"  response="0111111100011000000011110" foes="0111111100111100000011110" cont="0"/>
        <request index="9"  response="0111000010011000000011000" foes="0111000010111100000011000" cont="0"/>
        <request index="10" response="0000000010000000000000000" foes="0000000010000000000000000" cont="0"/>
        <request index="11" response="0000001110000001111110000" foes="0100001110000001111110000" cont="0"/>
        <request index="12" response="0000011110000000001001111" foes="1100011110000001111001111" cont="0"/>
        <request index="13" response="0000011110000000001001111" foes="1100011110000001111001111" cont="0"/>
        <request index="14" response="0011011110000001110001110" foes="0011011110000001110001110" cont="0"/>
        <request index="15" response="0000000000000000000000000" foes="0011000000000000000000000" cont="0"/>
        <request index="16" response="0000000000000000000000000" foes="0011000000111111000001000" cont="0"/>
        <request index="17" response="0000000000000000000000000" foes="1111000000111100111111000" cont="0"/>
        <request index="18" response="0000000000000000000000000" foes="1111000000111100111111000" cont="0"/>
        <request index="19" response="0000000000000000000000110" foes="1111000000111000110000110" cont="1"/>
        <request index="20" response="0000000000000000000000110" foes="0000000000000000110000110" cont="0"/>
        <request index="21" response="0000011111000000000001110" foes="0000011111100001110001110" cont="0"/>
        <request index="22" response="0000011111000000000001110" foes="0000011111100001110001110" cont="0"/>
        <request index="23" response="0000011100011100000011110" foes="0000011100011101110011110" cont="0"/>
        <request index="24" response="0000011100011000001011110" foes="0000011100011000001011110" cont="0"/>
    </junction>
    <junction id="47" type="priority" x="1325.58" y="146.09" incLanes="109_0 109_1 60_0 60_1 48_0 48_1" intLanes=":47_0_0 :47_0_1 :47_8_0 :47_3_0 :47_4_0 :47_5_0 :47_6_0 :47_6_1" shape="1313.39,129.31 1305.62,140.47 1307.01,141.84 1307.10,142.40 1306.80,142.88 1306.10,143.29 1304.99,143.61 1307.88,156.90 1310.82,156.62 1311.67,156.89 1312.12,157.42 1312.16,158.22 1311.79,159.29 1324.08,165.12 1326.59,158.20 1327.39,151.67 1326.47,145.51 1323.83,139.73 1319.47,134.33">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="472" type="priority" x="365.07" y="855.03" incLanes="613_0 613_1 473_0 473_1 -875_0 -875_1" intLanes=":472_0_0 :472_0_1 :472_8_0 :472_3_0 :472_4_0 :472_5_0 :472_6_0 :472_6_1" shape="370.34,871.89 380.76,863.15 379.77,861.39 379.82,860.72 380.23,860.18 381.01,859.79 382.15,859.54 380.29,846.07 376.45,846.50 373.16,846.67 370.41,846.57 368.21,846.20 366.55,845.56 365.44,844.66 354.86,853.20">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="488" type="priority" x="449.96" y="956.23" incLanes="489_0 489_1 -613_0 -613_1 -615_0 -615_1" intLanes=":488_0_0 :488_0_1 :488_8_0 :488_3_0 :488_4_0 :488_5_0 :488_6_0 :488_6_1" shape="462.59,947.06 450.60,940.64 448.90,941.83 447.73,941.55 446.33,940.69 444.72,939.25 442.89,937.23 432.47,945.97 433.46,947.66 433.40,948.24 432.98,948.65 432.19,948.87 431.04,948.93 430.68,962.52 438.04,962.26 444.58,961.08 450.30,958.97 455.21,955.93 459.31,951.96">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="49" type="priority" x="1353.39" y="352.79" incLanes="52_0 52_1 50_0 50_1" intLanes=":49_0_0 :49_0_1 :49_2_0 :49_2_1" shape="1347.01,359.32 1360.58,358.39 1359.99,354.67 1358.77,351.60 1356.93,349.16 1354.45,347.38 1351.35,346.23 1347.61,345.73">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="492" type="priority" x="584.50" y="1209.91" incLanes="-627_0 -627_1 493_0 493_1 -623_0 -623_1" intLanes=":492_0_0 :492_0_1 :492_8_0 :492_3_0 :492_4_0 :492_5_0 :492_6_0 :492_6_1" shape="583.27,1221.13 594.96,1214.18 594.28,1211.76 594.46,1210.45 594.99,1209.08 595.85,1207.64 597.07,1206.14 586.98,1197.02 585.18,1198.36 584.27,1198.54 583.35,1198.39 582.42,1197.93 581.49,1197.14 571.79,1206.67 574.56,1209.48 576.59,1211.58 578.19,1213.40 579.63,1215.32 581.23,1217.76">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="507" type="priority" x="1032.66" y="1175.91" incLanes="-640_0 -640_1 508_0 508_1 -639_0 -639_1" intLanes=":507_0_0 :507_0_1 :507_8_0 :507_3_0 :507_4_0 :507_5_0 :507_6_0 :507_6_1" shape="1042.64,1179.50 1037.96,1166.73 1034.65,1166.37 1032.38,1165.24 1029.72,1163.46 1026.65,1161.05 1023.17,1158.01 1013.99,1168.04 1015.19,1169.58 1015.21,1170.17 1014.84,1170.63 1014.09,1170.96 1012.96,1171.16 1014.39,1184.68 1020.51,1184.12 1025.07,1183.77 1028.81,1183.38 1032.50,1182.70 1036.86,1181.49">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="509" type="priority" x="884.32" y="1191.61" incLanes="639_0 639_1 510_0 510_1 -642_0 -642_1" intLanes=":509_0_0 :509_1_0 :509_2_0 :509_3_0 :509_3_1 :509_5_0 :509_5_1 :509_8_0" shape="900.09,1196.78 898.65,1183.26 896.60,1183.08 896.03,1182.64 895.76,1181.97 895.79,1181.08 896.12,1179.95 883.43,1175.05 881.39,1180.24 879.87,1184.10 878.75,1187.33 877.90,1190.63 877.19,1194.69 876.48,1200.22 889.99,1201.78 891.32,1199.46 892.74,1198.54 894.68,1197.79 897.13,1197.21">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="54" type="priority" x="1093.72" y="919.51" incLanes="-99_0 -99_1 -97_0 -97_1 55_0 55_1 -103_0 -103_1" intLanes=":54_0_0 :54_1_0 :54_1_1 :54_16_0 :54_4_0 :54_5_0 :54_5_1 :54_7_0 :54_8_0 :54_9_0 :54_9_1 :54_17_0 :54_12_0 :54_13_0 :54_13_1 :54_15_0" shape="1090.58,930.13 1103.24,925.18 1103.25,922.08 1104.05,920.21 1105.37,918.12 1107.22,915.82 1109.59,913.30 1099.99,903.66 1098.30,904.80 1097.60,904.82 1097.00,904.46 1096.49,903.73 1096.09,902.63 1082.98,906.28 1083.44,908.30 1083.56,909.96 1083.37,911.26 1082.84,912.20 1082.00,912.77 1080.83,912.98 1081.11,926.58 1083.60,926.63 1085.72,926.90 1087.48,927.38 1088.88,928.08 1089.91,929.00">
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
    <junction id="56" type="priority" x="1216.71" y="796.93" incLanes="-305_0 -305_1 57_0 57_1 97_0 97_1" intLanes=":56_0_0 :56_0_1 :56_2_0 :56_3_0 :56_3_1 :56_5_0 :56_6_0 :56_7_0 :56_7_1" shape="1224.28,801.46 1219.73,788.65 1215.67,789.84 1212.58,790.22 1209.95,790.01 1207.27,789.42 1204.05,788.66 1199.79,787.94 1198.09,801.44 1199.98,802.03 1200.36,802.52 1200.36,803.14 1199.98,803.88 1199.22,804.76 1208.82,814.39 1211.79,811.20 1213.89,808.63 1215.67,806.52 1217.64,804.73 1220.33,803.10">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="0"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="1137.00" y="475.94" incLanes="-36_0 -36_1 -22_0 -22_1 -20_0 -20_1 7_0 7_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_3_0 :6_4_0 :6_5_0 :6_5_1 :6_7_0 :6_8_0 :6_9_0 :6_10_0 :6_10_1 :6_12_0 :6_12_1 :6_16_0 :6_17_0" shape="1132.36,492.02 1145.83,490.15 1145.95,488.10 1146.36,487.52 1147.02,487.24 1147.91,487.25 1149.04,487.56 1153.69,474.78 1150.68,473.22 1149.85,472.36 1149.49,471.43 1149.58,470.44 1150.14,469.39 1139.12,461.42 1136.08,465.54 1133.66,468.51 1131.42,470.74 1128.92,472.68 1125.68,474.75 1121.28,477.39 1128.24,489.08 1130.22,488.49 1130.99,488.79 1131.60,489.47 1132.06,490.55">
        <request index="0"  response="0000110000000000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="1111110000000000" foes="1111110011100000" cont="0"/>
        <request index="2"  response="1111110000000000" foes="1111110011100000" cont="0"/>
        <request index="3"  response="1100001000000000" foes="1100001011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="1000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="1000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0111111000001110" foes="0111111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1100000011101000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1100000011100111" cont="0"/>
        <request index="11" response="0000000000000000" foes="1100000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000000010000110" cont="0"/>
        <request index="14" response="0000111000000000" foes="0000111010001110" cont="1"/>
        <request index="15" response="0000111000000000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="614" type="priority" x="221.88" y="950.15" incLanes="-679_0 -679_1 615_0 615_1 -651_0 -651_1 -645_0 -645_1 -675_0 -675_1" intLanes=":614_0_0 :614_1_0 :614_2_0 :614_2_1 :614_25_0 :614_5_0 :614_6_0 :614_7_0 :614_7_1 :614_9_0 :614_10_0 :614_11_0 :614_11_1 :614_26_0 :614_27_0 :614_15_0 :614_16_0 :614_17_0 :614_17_1 :614_19_0 :614_20_0 :614_21_0 :614_21_1 :614_23_0 :614_24_0" shape="215.63,970.13 229.22,969.76 229.23,965.91 229.50,962.76 230.02,960.32 230.79,958.59 231.81,957.56 233.09,957.25 233.45,943.65 231.34,942.59 230.70,941.32 230.34,939.56 230.25,937.30 230.44,934.54 216.92,933.06 216.33,934.99 215.82,935.41 215.15,935.47 214.34,935.18 213.38,934.52 204.82,945.09 206.69,947.04 207.70,949.16 207.84,951.45 207.12,953.91 205.53,956.54 203.07,959.35 212.69,968.96 214.27,967.83 214.84,967.84 215.25,968.22 215.51,968.99">
        <request index="0"  response="0000000000000000000000000" foes="0000000000000000001000000" cont="0"/>
        <request index="1"  response="0000000000000000000000000" foes="1111110000010000111000000" cont="0"/>
        <request index="2"  response="0000000000000000000000000" foes="1111001111110001111000000" cont="0"/>
        <request index="3"  response="0000000000000000000000000" foes="1111001111110001111000000" cont="0"/>
        <request index="4"  response="0000000000001100000000000" foes="1100001100001101111000000" cont="1"/>
        <request index="5"  response="0000000000001100000000000" foes="0000001100001100000000000" cont="0"/>
        <request index="6"  response="0000000000001100000011111" foes="1000001100001100000011111" cont="0"/>
        <request index="7"  response="0011000000111100000011110" foes="0111111100111100000011110" cont="0"/>
        <request index="8"  response="0011000000111100000011110" foes="0111111100111100000011110" cont="0"/>
        <request index="9"  response="0111000010111100000011100" foes="0111000110111100000011100" cont="0"/>
        <request index="10" response="0000000000000000000000000" foes="0000000010000000000000000" cont="0"/>
        <request index="11" response="0000000000000000000000000" foes="1100001110000001111110000" cont="0"/>
        <request index="12" response="0000000000000000000000000" foes="1100001110000001111110000" cont="0"/>
        <request index="13" response="0000000000000000000001110" foes="1100011110000001110001110" cont="1"/>
        <request index="14" response="0000000000000000000001100" foes="0011011110000001110001100" cont="1"/>
        <request index="15" response="0011000000000000000001100" foes="0011000000000000000001100" cont="0"/>
        <request index="16" response="0000000000111110000001100" foes="0011000000111111000001100" cont="0"/>
        <request index="17" response="0011000000111101111111100" foes="1111000000111101111111100" cont="0"/>
        <request index="18" response="0011000000111100111111100" foes="1111000000111100111111100" cont="0"/>
        <request index="19" response="0011000000110000110000010" foes="1111000000110000110000010" cont="0"/>
        <request index="20" response="0000000000000000110000010" foes="0000000000000000110000010" cont="0"/>
        <request index="21" response="0000000010100000000001110" foes="0000011111100001110001110" cont="0"/>
        <request index="22" response="0000000010100000000001110" foes="0000011111100001110001110" cont="0"/>
        <request index="23" response="0000011100011100110011110" foes="0000011100011101110011110" cont="0"/>
        <request index="24" response="0000011100011100001011110" foes="0000011100011100001011110" cont="0"/>
    </junction>
    <junction id="622" type="priority" x="480.10" y="1103.61" incLanes="623_0 623_1 -729_0 -729_1 -681_0 -681_1" intLanes=":622_0_0 :622_1_0 :622_2_0 :622_3_0 :622_3_1 :622_5_0 :622_5_1 :622_8_0" shape="483.78,1117.07 493.48,1107.54 492.29,1105.70 492.21,1104.84 492.46,1104.01 493.06,1103.21 494.00,1102.45 486.40,1091.17 482.15,1094.03 479.03,1096.19 476.53,1098.06 474.14,1100.07 471.35,1102.63 467.65,1106.16 477.08,1115.96 479.11,1114.85 480.20,1114.85 481.34,1115.22 482.53,1115.96">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="626" type="priority" x="657.73" y="1332.97" incLanes="1007_0 1007_1 856_0 856_1 627_0 627_1" intLanes=":626_0_0 :626_0_1 :626_8_0 :626_3_0 :626_4_0 :626_5_0 :626_6_0 :626_6_1" shape="656.33,1349.25 669.14,1344.67 668.83,1342.62 669.12,1341.95 669.70,1341.51 670.59,1341.31 671.76,1341.34 673.24,1327.82 669.70,1327.34 666.68,1326.74 664.18,1326.02 662.19,1325.18 660.73,1324.22 659.79,1323.14 648.10,1330.09 650.32,1333.94 651.82,1336.86 652.90,1339.35 653.82,1341.91 654.87,1345.04">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="63" type="priority" x="1085.08" y="78.34" incLanes="64_0 64_1 -107_0 -107_1 -319_0 -319_1 -309_0 -309_1" intLanes=":63_0_0 :63_1_0 :63_1_1 :63_16_0 :63_4_0 :63_5_0 :63_5_1 :63_7_0 :63_8_0 :63_9_0 :63_9_1 :63_17_0 :63_12_0 :63_13_0 :63_13_1 :63_15_0" shape="1085.87,92.87 1097.53,85.87 1096.81,83.85 1096.95,83.03 1097.41,82.34 1098.20,81.78 1099.32,81.35 1095.58,68.27 1092.73,68.87 1090.01,69.01 1087.42,68.69 1084.96,67.92 1082.63,66.68 1080.43,64.98 1071.31,75.07 1072.60,76.82 1072.73,77.67 1072.51,78.49 1071.95,79.30 1071.04,80.09 1079.00,91.12 1081.57,90.01 1082.75,90.09 1083.86,90.60 1084.90,91.52">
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
    <junction id="641" type="priority" x="865.37" y="1355.61" incLanes="-855_0 -855_1 -874_0 -874_1 642_0 642_1 -856_0 -856_1 -866_0 -866_1" intLanes=":641_0_0 :641_1_0 :641_2_0 :641_2_1 :641_4_0 :641_5_0 :641_6_0 :641_7_0 :641_7_1 :641_25_0 :641_10_0 :641_11_0 :641_11_1 :641_13_0 :641_14_0 :641_15_0 :641_16_0 :641_16_1 :641_26_0 :641_27_0 :641_20_0 :641_21_0 :641_22_0 :641_22_1 :641_24_0" shape="863.87,1374.16 876.89,1370.23 876.17,1367.22 875.97,1364.67 876.28,1362.57 877.11,1360.93 878.46,1359.74 880.32,1359.00 877.13,1345.78 875.02,1345.86 874.33,1345.49 873.88,1344.84 873.67,1343.93 873.70,1342.74 860.19,1341.18 859.69,1343.27 858.72,1344.92 857.29,1346.13 855.38,1346.90 853.01,1347.22 850.17,1347.11 848.70,1360.63 850.55,1361.34 850.88,1362.01 850.81,1362.89 850.34,1363.98 849.47,1365.28 860.29,1373.51 861.76,1372.17 862.40,1372.08 862.96,1372.39 863.45,1373.08">
        <request index="0"  response="0000000000000000001000000" foes="0000000000000000001000000" cont="0"/>
        <request index="1"  response="1111110000000000111000000" foes="1111110000010000111000000" cont="0"/>
        <request index="2"  response="0001001111000001111000000" foes="1111001111110001111000000" cont="0"/>
        <request index="3"  response="0001001111000001111000000" foes="1111001111110001111000000" cont="0"/>
        <request index="4"  response="1110001110001101111000000" foes="1110001110001101111000000" cont="0"/>
        <request index="5"  response="0000000000000000000000000" foes="0000000000001100000000000" cont="0"/>
        <request index="6"  response="0000000000000000000000000" foes="1000001000001100000011111" cont="0"/>
        <request index="7"  response="0000000000000000000000000" foes="0111111000111100000011110" cont="0"/>
        <request index="8"  response="0000000000000000000000000" foes="0111111000111100000011110" cont="0"/>
        <request index="9"  response="0000000110000000000000000" foes="0110000110111100000011100" cont="1"/>
        <request index="10" response="0000000110000000000000000" foes="0110000110000000000000000" cont="0"/>
        <request index="11" response="0000001110000001111100000" foes="1110001110000001111110000" cont="0"/>
        <request index="12" response="0000001110000001111100000" foes="1110001110000001111110000" cont="0"/>
        <request index="13" response="0000011110000001110001110" foes="1110011110000001110001110" cont="0"/>
        <request index="14" response="0001011110000001110001100" foes="0001011110000001110001100" cont="0"/>
        <request index="15" response="0000000000000000000000000" foes="0001000000000000000001100" cont="0"/>
        <request index="16" response="0000000000000000000000000" foes="0111000000111111000011100" cont="0"/>
        <request index="17" response="0000000000000000000000000" foes="0111000000111111000011100" cont="0"/>
        <request index="18" response="0000000000000000111000000" foes="1111000000111100111011100" cont="1"/>
        <request index="19" response="0000000000000000110000000" foes="1111000000110000110000010" cont="1"/>
        <request index="20" response="0000000000000000110000000" foes="0000000000000000110000010" cont="0"/>
        <request index="21" response="0000011111000000110000000" foes="0000011111100000110001110" cont="0"/>
        <request index="22" response="0000011110011111110001100" foes="0000011110011111110011110" cont="0"/>
        <request index="23" response="0000011110011111110001100" foes="0000011110011111110011110" cont="0"/>
        <request index="24" response="0000011000011100001001100" foes="0000011000011100001011110" cont="0"/>
    </junction>
    <junction id="644" type="priority" x="114.80" y="863.52" incLanes="1013_0 1013_1 645_0 645_1" intLanes=":644_0_0 :644_0_1 :644_2_0 :644_2_1" shape="108.87,879.23 122.45,878.46 131.01,867.89 123.76,862.84 117.94,860.57 113.54,861.07 110.56,864.35 109.01,870.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="650" type="priority" x="248.27" y="710.19" incLanes="875_0 875_1 651_0 651_1" intLanes=":650_0_0 :650_0_1 :650_2_0 :650_2_1" shape="253.24,727.19 263.83,718.65 257.46,711.78 252.03,708.12 247.54,707.68 243.99,710.47 241.39,716.48 239.73,725.70">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="674" type="priority" x="125.18" y="1046.88" incLanes="675_0 675_1 -1013_0 -1013_1 -1067_0 -1067_1 -1012_0 -1012_1" intLanes=":674_0_0 :674_0_1 :674_16_0 :674_17_0 :674_4_0 :674_5_0 :674_5_1 :674_7_0 :674_8_0 :674_9_0 :674_9_1 :674_11_0 :674_12_0 :674_13_0 :674_14_0 :674_14_1" shape="143.56,1038.11 133.94,1028.50 132.34,1029.63 131.76,1029.62 131.33,1029.24 131.03,1028.47 130.89,1027.33 117.31,1028.10 117.33,1030.14 117.13,1031.68 116.72,1032.74 116.10,1033.31 115.26,1033.40 114.20,1032.99 107.59,1044.88 110.34,1046.53 112.50,1048.11 114.07,1049.61 115.05,1051.04 115.45,1052.40 115.26,1053.68 127.95,1058.58 130.09,1053.53 132.04,1049.96 134.08,1047.26 136.50,1044.80 139.57,1041.96">
        <request index="0"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="2"  response="1110000000000000" foes="1110100011100000" cont="1"/>
        <request index="3"  response="1110000000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100000000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100000000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100000000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010000000001100" foes="0010111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111010001100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111001111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111001111100" cont="0"/>
    </junction>
    <junction id="678" type="priority" x="228.13" y="1179.83" incLanes="-881_0 -881_1 -879_0 -879_1 679_0 679_1 -889_0 -889_1" intLanes=":678_0_0 :678_1_0 :678_1_1 :678_16_0 :678_4_0 :678_5_0 :678_5_1 :678_7_0 :678_8_0 :678_9_0 :678_9_1 :678_17_0 :678_12_0 :678_13_0 :678_13_1 :678_15_0" shape="224.57,1198.23 237.95,1195.80 237.95,1193.81 238.31,1193.29 238.91,1193.08 239.75,1193.19 240.83,1193.62 246.81,1181.41 243.14,1179.45 240.13,1177.51 237.78,1175.56 236.08,1173.63 235.04,1171.70 234.66,1169.78 221.07,1170.15 220.59,1172.47 219.95,1173.36 219.03,1174.08 217.83,1174.63 216.36,1175.00 218.72,1188.39 221.12,1189.18 222.15,1190.51 223.07,1192.46 223.88,1195.03">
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
    <junction id="680" type="priority" x="342.74" y="1235.96" incLanes="681_0 681_1 879_0 879_1" intLanes=":680_0_0 :680_0_1 :680_2_0 :680_2_1" shape="350.89,1237.55 341.45,1227.75 335.47,1239.97 338.27,1241.06 340.98,1241.56 343.60,1241.46 346.12,1240.75 348.55,1239.45">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="728" type="dead_end" x="590.72" y="1029.07" incLanes="729_0 729_1" intLanes="" shape="590.72,1029.07 586.92,1023.44 590.72,1029.07"/>
    <junction id="834" type="priority" x="1473.99" y="835.95" incLanes="-994_0 -994_1 835_0 835_1 846_0 846_1" intLanes=":834_0_0 :834_1_0 :834_1_1 :834_3_0 :834_3_1 :834_8_0 :834_6_0 :834_7_0" shape="1475.77,847.02 1485.14,837.16 1482.37,834.48 1480.39,832.41 1478.89,830.59 1477.54,828.64 1476.04,826.20 1474.05,822.89 1462.41,829.91 1463.16,832.03 1463.07,832.96 1462.68,833.80 1461.97,834.56 1460.95,835.23 1467.37,847.22 1470.75,845.88 1472.22,845.69 1473.55,845.82 1474.73,846.26">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="854" type="dead_end" x="901.36" y="1474.86" incLanes="855_0 855_1" intLanes="" shape="901.36,1474.86 907.87,1472.90 901.36,1474.86"/>
    <junction id="865" type="priority" x="729.63" y="1533.98" incLanes="866_0 866_1 -1007_0 -1007_1" intLanes=":865_0_0 :865_0_1 :865_2_0 :865_2_1" shape="742.64,1528.12 731.81,1519.89 719.01,1524.47 722.01,1531.13 725.39,1535.37 729.14,1537.19 733.26,1536.58 737.76,1533.56">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="87" type="priority" x="1186.63" y="49.34" incLanes="-109_0 -109_1 107_0 107_1 88_0 88_1" intLanes=":87_0_0 :87_1_0 :87_1_1 :87_3_0 :87_3_1 :87_8_0 :87_6_0 :87_7_0" shape="1193.88,62.67 1201.65,51.51 1196.92,48.73 1191.92,46.77 1186.65,45.64 1181.11,45.35 1175.30,45.88 1169.23,47.24 1172.96,60.31 1174.98,60.13 1175.58,60.45 1175.90,61.05 1175.95,61.92 1175.73,63.07 1188.83,66.73 1190.18,63.46 1190.98,62.55 1191.86,62.11 1192.83,62.15">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="873" type="dead_end" x="1068.24" y="1306.68" incLanes="874_0 874_1" intLanes="" shape="1068.24,1306.68 1066.64,1300.07 1068.24,1306.68"/>
    <junction id="880" type="dead_end" x="268.17" y="1399.70" incLanes="881_0 881_1" intLanes="" shape="268.17,1399.70 274.86,1398.48 268.17,1399.70"/>
    <junction id="888" type="priority" x="62.58" y="1208.91" incLanes="889_0 889_1 1012_0 1012_1" intLanes=":888_0_0 :888_0_1 :888_2_0 :888_2_1" shape="75.61,1213.52 73.26,1200.13 60.57,1195.23 58.58,1201.98 58.39,1207.24 59.99,1211.03 63.40,1213.34 68.61,1214.17">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="93" type="priority" x="1052.99" y="299.63" incLanes="94_0 94_1 -125_0 -125_1 -111_0 -111_1 -183_0 -183_1" intLanes=":93_0_0 :93_0_1 :93_16_0 :93_17_0 :93_4_0 :93_5_0 :93_5_1 :93_7_0 :93_8_0 :93_9_0 :93_9_1 :93_11_0 :93_12_0 :93_13_0 :93_14_0 :93_14_1" shape="1065.41,295.35 1054.96,286.65 1052.81,287.67 1051.41,287.41 1049.78,286.64 1047.94,285.36 1045.88,283.57 1036.54,293.46 1037.40,295.18 1037.02,295.97 1036.09,296.70 1034.63,297.39 1032.63,298.02 1036.12,311.16 1038.07,310.98 1038.57,311.28 1038.75,311.83 1038.62,312.63 1038.17,313.69 1050.28,319.88 1053.04,314.38 1055.07,310.28 1056.85,306.96 1058.85,303.78 1061.54,300.12">
        <request index="0"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="2"  response="1110000000000000" foes="1110100011100000" cont="1"/>
        <request index="3"  response="1110000000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100011000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100011000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010011000001100" foes="0010111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000000001000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000000001000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111010001100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111001111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111001111100" cont="0"/>
    </junction>
    <junction id="98" type="priority" x="1135.47" y="1026.23" incLanes="-328_0 -328_1 -334_0 -334_1 99_0 99_1 -340_0 -340_1" intLanes=":98_0_0 :98_1_0 :98_1_1 :98_3_0 :98_4_0 :98_5_0 :98_5_1 :98_16_0 :98_8_0 :98_9_0 :98_9_1 :98_11_0 :98_12_0 :98_13_0 :98_13_1 :98_17_0" shape="1145.08,1040.01 1152.13,1028.38 1150.61,1027.00 1150.43,1026.31 1150.62,1025.63 1151.20,1024.95 1152.15,1024.27 1145.23,1012.56 1143.26,1013.60 1141.55,1014.23 1140.11,1014.44 1138.95,1014.24 1138.06,1013.62 1137.44,1012.58 1124.77,1017.54 1125.21,1019.88 1124.98,1020.80 1124.45,1021.55 1123.61,1022.14 1122.47,1022.55 1125.86,1035.72 1128.76,1035.23 1131.79,1035.22 1134.93,1035.70 1138.20,1036.65 1141.58,1038.09">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="993" type="dead_end" x="1642.25" y="995.83" incLanes="994_0 994_1" intLanes="" shape="1642.25,995.83 1646.94,990.90 1642.25,995.83"/>

    <junction id=":1_16_0" type="internal" x="926.64" y="602.06" incLanes=":1_3_0 -5_0 -5_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_9_1 :1_13_0 :1_13_1 :1_15_0"/>
    <junction id=":1_17_0" type="internal" x="912.34" y="605.87" incLanes=":1_11_0 -7_0 -7_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_13_0 :1_13_1 :1_15_0"/>
    <junction id=":102_9_0" type="internal" x="892.33" y="919.57" incLanes=":102_5_0 103_0 103_1" intLanes=":102_1_0 :102_1_1 :102_7_0 :102_7_1"/>
    <junction id=":124_8_0" type="internal" x="930.26" y="192.71" incLanes=":124_7_0 309_0 309_1" intLanes=":124_1_0 :124_3_0 :124_3_1"/>
    <junction id=":14_8_0" type="internal" x="886.69" y="771.75" incLanes=":14_2_0 17_0 17_1" intLanes=":14_4_0 :14_6_0 :14_6_1"/>
    <junction id=":19_16_0" type="internal" x="1237.03" y="334.76" incLanes=":19_7_0 20_0 20_1" intLanes=":19_1_0 :19_1_1 :19_3_0 :19_9_0 :19_9_1 :19_11_0 :19_12_0 :19_13_0 :19_13_1"/>
    <junction id=":19_17_0" type="internal" x="1226.70" y="350.26" incLanes=":19_15_0 -48_0 -48_1" intLanes=":19_1_0 :19_1_1 :19_3_0 :19_4_0 :19_5_0 :19_5_1 :19_9_0 :19_9_1 :19_11_0"/>
    <junction id=":21_8_0" type="internal" x="1366.99" y="552.43" incLanes=":21_2_0 -51_0 -51_1" intLanes=":21_4_0 :21_6_0 :21_6_1"/>
    <junction id=":290_16_0" type="internal" x="737.90" y="847.91" incLanes=":290_7_0 -341_0 -341_1" intLanes=":290_1_0 :290_1_1 :290_3_0 :290_9_0 :290_9_1 :290_11_0 :290_12_0 :290_13_0 :290_13_1"/>
    <junction id=":290_17_0" type="internal" x="736.36" y="862.58" incLanes=":290_15_0 307_0 307_1" intLanes=":290_1_0 :290_1_1 :290_3_0 :290_4_0 :290_5_0 :290_5_1 :290_9_0 :290_9_1 :290_11_0"/>
    <junction id=":302_9_0" type="internal" x="738.54" y="1045.01" incLanes=":302_2_0 -493_0 -493_1" intLanes=":302_4_0 :302_4_1 :302_7_0 :302_7_1"/>
    <junction id=":339_8_0" type="internal" x="925.32" y="1085.72" incLanes=":339_7_0 340_0 340_1" intLanes=":339_1_0 :339_3_0 :339_3_1"/>
    <junction id=":35_8_0" type="internal" x="1172.08" y="672.72" incLanes=":35_2_0 -53_0 -53_1" intLanes=":35_4_0 :35_6_0 :35_6_1"/>
    <junction id=":356_8_0" type="internal" x="501.67" y="835.25" incLanes=":356_5_0 357_0 357_1" intLanes=":356_1_0 :356_1_1 :356_7_0"/>
    <junction id=":4_8_0" type="internal" x="716.79" y="678.20" incLanes=":4_2_0 5_0 5_1" intLanes=":4_4_0 :4_6_0 :4_6_1"/>
    <junction id=":41_16_0" type="internal" x="1068.96" y="779.17" incLanes=":41_7_0 42_0 42_1" intLanes=":41_1_0 :41_1_1 :41_3_0 :41_9_0 :41_9_1 :41_11_0 :41_12_0 :41_13_0 :41_13_1"/>
    <junction id=":41_17_0" type="internal" x="1049.54" y="775.43" incLanes=":41_15_0 -57_0 -57_1" intLanes=":41_1_0 :41_1_1 :41_3_0 :41_4_0 :41_5_0 :41_5_1 :41_9_0 :41_9_1 :41_11_0"/>
    <junction id=":45_25_0" type="internal" x="1152.44" y="194.21" incLanes=":45_3_0 -64_0 -64_1" intLanes=":45_6_0 :45_7_0 :45_7_1 :45_9_0 :45_12_0 :45_12_1 :45_14_0 :45_15_0 :45_16_0 :45_17_0 :45_17_1 :45_21_0 :45_21_1 :45_23_0 :45_24_0"/>
    <junction id=":45_26_0" type="internal" x="1152.44" y="194.20" incLanes=":45_4_0 -64_0 -64_1" intLanes=":45_6_0 :45_7_0 :45_7_1 :45_9_0 :45_10_0 :45_11_0 :45_16_0 :45_17_0 :45_17_1 :45_23_0 :45_24_0"/>
    <junction id=":45_27_0" type="internal" x="1144.29" y="175.83" incLanes=":45_19_0 46_0 46_1" intLanes=":45_0_0 :45_1_0 :45_1_1 :45_6_0 :45_7_0 :45_7_1 :45_12_0 :45_12_1 :45_14_0 :45_21_0 :45_21_1 :45_23_0 :45_24_0"/>
    <junction id=":47_8_0" type="internal" x="1314.79" y="138.40" incLanes=":47_2_0 48_0 48_1" intLanes=":47_4_0 :47_6_0 :47_6_1"/>
    <junction id=":472_8_0" type="internal" x="370.73" y="863.11" incLanes=":472_2_0 -875_0 -875_1" intLanes=":472_4_0 :472_6_0 :472_6_1"/>
    <junction id=":488_8_0" type="internal" x="452.99" y="950.23" incLanes=":488_2_0 -615_0 -615_1" intLanes=":488_4_0 :488_6_0 :488_6_1"/>
    <junction id=":492_8_0" type="internal" x="585.92" y="1214.19" incLanes=":492_2_0 -623_0 -623_1" intLanes=":492_4_0 :492_6_0 :492_6_1"/>
    <junction id=":507_8_0" type="internal" x="1036.50" y="1175.21" incLanes=":507_2_0 -639_0 -639_1" intLanes=":507_4_0 :507_6_0 :507_6_1"/>
    <junction id=":509_8_0" type="internal" x="883.06" y="1196.17" incLanes=":509_7_0 510_0 510_1" intLanes=":509_1_0 :509_3_0 :509_3_1"/>
    <junction id=":54_16_0" type="internal" x="1094.56" y="923.89" incLanes=":54_3_0 55_0 55_1" intLanes=":54_5_0 :54_5_1 :54_7_0 :54_8_0 :54_9_0 :54_9_1 :54_13_0 :54_13_1 :54_15_0"/>
    <junction id=":54_17_0" type="internal" x="1092.21" y="910.73" incLanes=":54_11_0 -99_0 -99_1" intLanes=":54_0_0 :54_1_0 :54_1_1 :54_5_0 :54_5_1 :54_7_0 :54_13_0 :54_13_1 :54_15_0"/>
    <junction id=":6_16_0" type="internal" x="1128.95" y="479.45" incLanes=":6_14_0 -20_0 -20_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_7_0 :6_8_0 :6_9_0 :6_10_0 :6_10_1"/>
    <junction id=":6_17_0" type="internal" x="1127.97" y="480.10" incLanes=":6_15_0 -20_0 -20_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_4_0 :6_5_0 :6_5_1 :6_9_0 :6_10_0 :6_10_1"/>
    <junction id=":614_25_0" type="internal" x="221.44" y="960.12" incLanes=":614_4_0 -651_0 -651_1" intLanes=":614_6_0 :614_7_0 :614_7_1 :614_9_0 :614_10_0 :614_11_0 :614_11_1 :614_16_0 :614_17_0 :614_17_1 :614_23_0 :614_24_0"/>
    <junction id=":614_26_0" type="internal" x="224.16" y="938.88" incLanes=":614_13_0 -679_0 -679_1" intLanes=":614_0_0 :614_1_0 :614_2_0 :614_2_1 :614_6_0 :614_7_0 :614_7_1 :614_9_0 :614_16_0 :614_17_0 :614_17_1 :614_19_0 :614_23_0 :614_24_0"/>
    <junction id=":614_27_0" type="internal" x="224.15" y="939.02" incLanes=":614_14_0 -679_0 -679_1" intLanes=":614_1_0 :614_2_0 :614_2_1 :614_7_0 :614_7_1 :614_9_0 :614_16_0 :614_17_0 :614_17_1 :614_19_0 :614_20_0 :614_21_0 :614_21_1"/>
    <junction id=":622_8_0" type="internal" x="475.61" y="1106.75" incLanes=":622_7_0 -729_0 -729_1" intLanes=":622_1_0 :622_3_0 :622_3_1"/>
    <junction id=":626_8_0" type="internal" x="659.84" y="1341.41" incLanes=":626_2_0 627_0 627_1" intLanes=":626_4_0 :626_6_0 :626_6_1"/>
    <junction id=":63_16_0" type="internal" x="1088.35" y="85.74" incLanes=":63_3_0 -319_0 -319_1" intLanes=":63_5_0 :63_5_1 :63_7_0 :63_8_0 :63_9_0 :63_9_1 :63_13_0 :63_13_1 :63_15_0"/>
    <junction id=":63_17_0" type="internal" x="1080.99" y="73.55" incLanes=":63_11_0 64_0 64_1" intLanes=":63_0_0 :63_1_0 :63_1_1 :63_5_0 :63_5_1 :63_7_0 :63_13_0 :63_13_1 :63_15_0"/>
    <junction id=":641_25_0" type="internal" x="872.22" y="1354.64" incLanes=":641_9_0 -856_0 -856_1" intLanes=":641_2_0 :641_2_1 :641_4_0 :641_11_0 :641_11_1 :641_13_0 :641_14_0 :641_15_0 :641_16_0 :641_16_1 :641_21_0 :641_22_0 :641_22_1"/>
    <junction id=":641_26_0" type="internal" x="854.32" y="1353.34" incLanes=":641_18_0 -874_0 -874_1" intLanes=":641_2_0 :641_2_1 :641_4_0 :641_5_0 :641_6_0 :641_7_0 :641_7_1 :641_11_0 :641_11_1 :641_13_0 :641_14_0 :641_21_0 :641_22_0 :641_22_1 :641_24_0"/>
    <junction id=":641_27_0" type="internal" x="852.84" y="1353.24" incLanes=":641_19_0 -874_0 -874_1" intLanes=":641_0_0 :641_1_0 :641_6_0 :641_7_0 :641_7_1 :641_13_0 :641_14_0 :641_21_0 :641_22_0 :641_22_1 :641_24_0"/>
    <junction id=":674_16_0" type="internal" x="134.88" y="1038.54" incLanes=":674_2_0 -1012_0 -1012_1" intLanes=":674_5_0 :674_5_1 :674_7_0 :674_11_0 :674_12_0 :674_13_0 :674_14_0 :674_14_1"/>
    <junction id=":674_17_0" type="internal" x="137.07" y="1036.27" incLanes=":674_3_0 -1012_0 -1012_1" intLanes=":674_5_0 :674_5_1 :674_7_0 :674_8_0 :674_9_0 :674_9_1 :674_13_0 :674_14_0 :674_14_1"/>
    <junction id=":678_16_0" type="internal" x="229.73" y="1193.43" incLanes=":678_3_0 679_0 679_1" intLanes=":678_5_0 :678_5_1 :678_7_0 :678_8_0 :678_9_0 :678_9_1 :678_13_0 :678_13_1 :678_15_0"/>
    <junction id=":678_17_0" type="internal" x="229.01" y="1174.51" incLanes=":678_11_0 -881_0 -881_1" intLanes=":678_0_0 :678_1_0 :678_1_1 :678_5_0 :678_5_1 :678_7_0 :678_13_0 :678_13_1 :678_15_0"/>
    <junction id=":834_8_0" type="internal" x="1471.84" y="830.62" incLanes=":834_5_0 -994_0 -994_1" intLanes=":834_1_0 :834_1_1 :834_7_0"/>
    <junction id=":87_8_0" type="internal" x="1179.25" y="51.32" incLanes=":87_5_0 -109_0 -109_1" intLanes=":87_1_0 :87_1_1 :87_7_0"/>
    <junction id=":93_16_0" type="internal" x="1058.12" y="295.20" incLanes=":93_2_0 -183_0 -183_1" intLanes=":93_5_0 :93_5_1 :93_7_0 :93_11_0 :93_12_0 :93_13_0 :93_14_0 :93_14_1"/>
    <junction id=":93_17_0" type="internal" x="1058.84" y="294.23" incLanes=":93_3_0 -183_0 -183_1" intLanes=":93_5_0 :93_5_1 :93_7_0 :93_8_0 :93_9_0 :93_9_1 :93_13_0 :93_14_0 :93_14_1"/>
    <junction id=":98_16_0" type="internal" x="1142.70" y="1022.93" incLanes=":98_7_0 -340_0 -340_1" intLanes=":98_1_0 :98_1_1 :98_3_0 :98_9_0 :98_9_1 :98_11_0 :98_12_0 :98_13_0 :98_13_1"/>
    <junction id=":98_17_0" type="internal" x="1128.85" y="1026.80" incLanes=":98_15_0 -334_0 -334_1" intLanes=":98_1_0 :98_1_1 :98_3_0 :98_4_0 :98_5_0 :98_5_1 :98_9_0 :98_9_1 :98_11_0"/>

    <connection from="-1007" to="-866" fromLane="0" toLane="0" via=":865_2_0" dir="r" state="M"/>
    <connection from="-1007" to="-866" fromLane="1" toLane="1" via=":865_2_1" dir="r" state="M"/>
    <connection from="-1012" to="1067" fromLane="0" toLane="0" via=":674_12_0" dir="r" state="M"/>
    <connection from="-1012" to="1013" fromLane="0" toLane="1" via=":674_13_0" dir="R" state="M"/>
    <connection from="-1012" to="-675" fromLane="0" toLane="0" via=":674_14_0" dir="s" state="M"/>
    <connection from="-1012" to="-675" fromLane="1" toLane="1" via=":674_14_1" dir="s" state="M"/>
    <connection from="-1013" to="-675" fromLane="0" toLane="0" via=":674_4_0" dir="r" state="m"/>
    <connection from="-1013" to="1012" fromLane="0" toLane="0" via=":674_5_0" dir="s" state="m"/>
    <connection from="-1013" to="1012" fromLane="1" toLane="1" via=":674_5_1" dir="s" state="m"/>
    <connection from="-1013" to="1067" fromLane="1" toLane="1" via=":674_7_0" dir="l" state="m"/>
    <connection from="-103" to="-55" fromLane="0" toLane="0" via=":54_12_0" dir="r" state="m"/>
    <connection from="-103" to="97" fromLane="0" toLane="0" via=":54_13_0" dir="s" state="m"/>
    <connection from="-103" to="97" fromLane="1" toLane="1" via=":54_13_1" dir="s" state="m"/>
    <connection from="-103" to="99" fromLane="1" toLane="1" via=":54_15_0" dir="l" state="m"/>
    <connection from="-1067" to="1013" fromLane="0" toLane="0" via=":674_8_0" dir="r" state="M"/>
    <connection from="-1067" to="-675" fromLane="0" toLane="0" via=":674_9_0" dir="R" state="m"/>
    <connection from="-1067" to="-675" fromLane="1" toLane="1" via=":674_9_1" dir="R" state="m"/>
    <connection from="-1067" to="1012" fromLane="1" toLane="1" via=":674_11_0" dir="l" state="m"/>
    <connection from="-107" to="-64" fromLane="0" toLane="0" via=":63_4_0" dir="r" state="m"/>
    <connection from="-107" to="309" fromLane="0" toLane="0" via=":63_5_0" dir="s" state="m"/>
    <connection from="-107" to="309" fromLane="1" toLane="1" via=":63_5_1" dir="s" state="m"/>
    <connection from="-107" to="319" fromLane="1" toLane="1" via=":63_7_0" dir="l" state="m"/>
    <connection from="-109" to="-88" fromLane="0" toLane="0" via=":87_0_0" dir="r" state="M"/>
    <connection from="-109" to="-107" fromLane="0" toLane="0" via=":87_1_0" dir="R" state="M"/>
    <connection from="-109" to="-107" fromLane="1" toLane="1" via=":87_1_1" dir="R" state="M"/>
    <connection from="-111" to="125" fromLane="0" toLane="0" via=":93_8_0" dir="r" state="M"/>
    <connection from="-111" to="-94" fromLane="0" toLane="0" via=":93_9_0" dir="s" state="m"/>
    <connection from="-111" to="-94" fromLane="1" toLane="1" via=":93_9_1" dir="s" state="m"/>
    <connection from="-111" to="183" fromLane="1" toLane="1" via=":93_11_0" dir="l" state="m"/>
    <connection from="-125" to="-94" fromLane="0" toLane="0" via=":93_4_0" dir="r" state="m"/>
    <connection from="-125" to="183" fromLane="0" toLane="0" via=":93_5_0" dir="L" state="m"/>
    <connection from="-125" to="183" fromLane="1" toLane="1" via=":93_5_1" dir="L" state="m"/>
    <connection from="-125" to="111" fromLane="1" toLane="1" via=":93_7_0" dir="l" state="m"/>
    <connection from="-15" to="5" fromLane="0" toLane="0" via=":1_12_0" dir="r" state="m"/>
    <connection from="-15" to="3" fromLane="0" toLane="0" via=":1_13_0" dir="R" state="m"/>
    <connection from="-15" to="3" fromLane="1" toLane="1" via=":1_13_1" dir="R" state="m"/>
    <connection from="-15" to="7" fromLane="1" toLane="1" via=":1_15_0" dir="l" state="m"/>
    <connection from="-17" to="307" fromLane="0" toLane="0" via=":4_3_0" dir="r" state="m"/>
    <connection from="-17" to="-5" fromLane="1" toLane="1" via=":4_4_0" dir="l" state="m"/>
    <connection from="-183" to="111" fromLane="0" toLane="0" via=":93_12_0" dir="r" state="M"/>
    <connection from="-183" to="125" fromLane="0" toLane="1" via=":93_13_0" dir="R" state="M"/>
    <connection from="-183" to="-94" fromLane="0" toLane="0" via=":93_14_0" dir="s" state="M"/>
    <connection from="-183" to="-94" fromLane="1" toLane="1" via=":93_14_1" dir="s" state="M"/>
    <connection from="-20" to="22" fromLane="0" toLane="0" via=":6_8_0" dir="r" state="M"/>
    <connection from="-20" to="36" fromLane="0" toLane="1" via=":6_9_0" dir="R" state="M"/>
    <connection from="-20" to="-7" fromLane="0" toLane="0" via=":6_10_0" dir="s" state="M"/>
    <connection from="-20" to="-7" fromLane="1" toLane="1" via=":6_10_1" dir="s" state="M"/>
    <connection from="-22" to="36" fromLane="0" toLane="0" via=":6_4_0" dir="r" state="M"/>
    <connection from="-22" to="-7" fromLane="0" toLane="0" via=":6_5_0" dir="R" state="m"/>
    <connection from="-22" to="-7" fromLane="1" toLane="1" via=":6_5_1" dir="R" state="m"/>
    <connection from="-22" to="20" fromLane="1" toLane="1" via=":6_7_0" dir="l" state="m"/>
    <connection from="-291" to="-103" fromLane="0" toLane="0" via=":102_3_0" dir="s" state="M"/>
    <connection from="-291" to="-103" fromLane="1" toLane="1" via=":102_3_1" dir="s" state="M"/>
    <connection from="-291" to="303" fromLane="1" toLane="1" via=":102_5_0" dir="l" state="m"/>
    <connection from="-3" to="7" fromLane="0" toLane="0" via=":1_4_0" dir="r" state="m"/>
    <connection from="-3" to="15" fromLane="0" toLane="0" via=":1_5_0" dir="L" state="m"/>
    <connection from="-3" to="15" fromLane="1" toLane="1" via=":1_5_1" dir="L" state="m"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_7_0" dir="l" state="m"/>
    <connection from="-303" to="291" fromLane="0" toLane="0" via=":102_6_0" dir="r" state="m"/>
    <connection from="-303" to="-103" fromLane="0" toLane="0" via=":102_7_0" dir="s" state="m"/>
    <connection from="-303" to="-103" fromLane="1" toLane="1" via=":102_7_1" dir="s" state="m"/>
    <connection from="-305" to="-97" fromLane="0" toLane="0" via=":56_0_0" dir="R" state="M"/>
    <connection from="-305" to="-97" fromLane="1" toLane="1" via=":56_0_1" dir="R" state="M"/>
    <connection from="-305" to="-57" fromLane="1" toLane="1" via=":56_2_0" dir="s" state="m"/>
    <connection from="-307" to="-5" fromLane="0" toLane="0" via=":4_0_0" dir="L" state="M"/>
    <connection from="-307" to="-5" fromLane="1" toLane="1" via=":4_0_1" dir="L" state="M"/>
    <connection from="-307" to="17" fromLane="1" toLane="1" via=":4_2_0" dir="l" state="m"/>
    <connection from="-309" to="319" fromLane="0" toLane="0" via=":63_12_0" dir="r" state="m"/>
    <connection from="-309" to="107" fromLane="0" toLane="0" via=":63_13_0" dir="s" state="m"/>
    <connection from="-309" to="107" fromLane="1" toLane="1" via=":63_13_1" dir="s" state="m"/>
    <connection from="-309" to="-64" fromLane="1" toLane="1" via=":63_15_0" dir="l" state="m"/>
    <connection from="-319" to="107" fromLane="0" toLane="0" via=":63_8_0" dir="r" state="M"/>
    <connection from="-319" to="-64" fromLane="0" toLane="0" via=":63_9_0" dir="s" state="M"/>
    <connection from="-319" to="-64" fromLane="1" toLane="1" via=":63_9_1" dir="s" state="M"/>
    <connection from="-319" to="309" fromLane="1" toLane="1" via=":63_11_0" dir="l" state="m"/>
    <connection from="-320" to="-111" fromLane="0" toLane="0" via=":110_2_0" dir="r" state="M"/>
    <connection from="-320" to="-111" fromLane="1" toLane="1" via=":110_2_1" dir="r" state="M"/>
    <connection from="-323" to="-183" fromLane="0" toLane="0" via=":182_2_0" dir="s" state="M"/>
    <connection from="-323" to="-183" fromLane="1" toLane="1" via=":182_2_1" dir="s" state="M"/>
    <connection from="-328" to="340" fromLane="0" toLane="0" via=":98_0_0" dir="r" state="m"/>
    <connection from="-328" to="-99" fromLane="0" toLane="0" via=":98_1_0" dir="s" state="m"/>
    <connection from="-328" to="-99" fromLane="1" toLane="1" via=":98_1_1" dir="s" state="m"/>
    <connection from="-328" to="334" fromLane="1" toLane="1" via=":98_3_0" dir="l" state="m"/>
    <connection from="-334" to="328" fromLane="0" toLane="0" via=":98_4_0" dir="r" state="M"/>
    <connection from="-334" to="340" fromLane="0" toLane="0" via=":98_5_0" dir="s" state="M"/>
    <connection from="-334" to="340" fromLane="1" toLane="1" via=":98_5_1" dir="s" state="M"/>
    <connection from="-334" to="-99" fromLane="1" toLane="1" via=":98_7_0" dir="l" state="m"/>
    <connection from="-340" to="-99" fromLane="0" toLane="0" via=":98_12_0" dir="r" state="M"/>
    <connection from="-340" to="334" fromLane="0" toLane="0" via=":98_13_0" dir="s" state="M"/>
    <connection from="-340" to="334" fromLane="1" toLane="1" via=":98_13_1" dir="s" state="M"/>
    <connection from="-340" to="328" fromLane="1" toLane="1" via=":98_15_0" dir="l" state="m"/>
    <connection from="-341" to="357" fromLane="0" toLane="0" via=":290_12_0" dir="r" state="M"/>
    <connection from="-341" to="-307" fromLane="0" toLane="0" via=":290_13_0" dir="s" state="M"/>
    <connection from="-341" to="-307" fromLane="1" toLane="1" via=":290_13_1" dir="s" state="M"/>
    <connection from="-341" to="-291" fromLane="1" toLane="1" via=":290_15_0" dir="l" state="m"/>
    <connection from="-357" to="-307" fromLane="0" toLane="0" via=":290_8_0" dir="r" state="m"/>
    <connection from="-357" to="-291" fromLane="0" toLane="0" via=":290_9_0" dir="s" state="m"/>
    <connection from="-357" to="-291" fromLane="1" toLane="1" via=":290_9_1" dir="s" state="m"/>
    <connection from="-357" to="341" fromLane="1" toLane="1" via=":290_11_0" dir="l" state="m"/>
    <connection from="-36" to="-7" fromLane="0" toLane="0" via=":6_0_0" dir="r" state="m"/>
    <connection from="-36" to="20" fromLane="0" toLane="0" via=":6_1_0" dir="s" state="m"/>
    <connection from="-36" to="20" fromLane="1" toLane="1" via=":6_1_1" dir="s" state="m"/>
    <connection from="-36" to="22" fromLane="1" toLane="1" via=":6_3_0" dir="l" state="m"/>
    <connection from="-42" to="-17" fromLane="0" toLane="0" via=":14_0_0" dir="s" state="M"/>
    <connection from="-42" to="-17" fromLane="1" toLane="1" via=":14_0_1" dir="s" state="M"/>
    <connection from="-42" to="-15" fromLane="1" toLane="1" via=":14_2_0" dir="l" state="m"/>
    <connection from="-46" to="48" fromLane="0" toLane="0" via=":19_8_0" dir="r" state="m"/>
    <connection from="-46" to="50" fromLane="0" toLane="0" via=":19_9_0" dir="R" state="m"/>
    <connection from="-46" to="50" fromLane="1" toLane="1" via=":19_9_1" dir="R" state="m"/>
    <connection from="-46" to="-20" fromLane="1" toLane="1" via=":19_11_0" dir="l" state="m"/>
    <connection from="-473" to="-357" fromLane="0" toLane="0" via=":356_3_0" dir="s" state="M"/>
    <connection from="-473" to="-357" fromLane="1" toLane="1" via=":356_3_1" dir="s" state="M"/>
    <connection from="-473" to="489" fromLane="1" toLane="1" via=":356_5_0" dir="l" state="m"/>
    <connection from="-48" to="50" fromLane="0" toLane="0" via=":19_4_0" dir="r" state="M"/>
    <connection from="-48" to="-20" fromLane="0" toLane="0" via=":19_5_0" dir="s" state="M"/>
    <connection from="-48" to="-20" fromLane="1" toLane="1" via=":19_5_1" dir="s" state="M"/>
    <connection from="-48" to="46" fromLane="1" toLane="1" via=":19_7_0" dir="l" state="m"/>
    <connection from="-489" to="473" fromLane="0" toLane="0" via=":356_6_0" dir="r" state="m"/>
    <connection from="-489" to="-357" fromLane="1" toLane="1" via=":356_7_0" dir="l" state="m"/>
    <connection from="-493" to="-341" fromLane="0" toLane="0" via=":302_6_0" dir="R" state="M"/>
    <connection from="-493" to="-303" fromLane="0" toLane="0" via=":302_7_0" dir="s" state="M"/>
    <connection from="-493" to="-303" fromLane="1" toLane="1" via=":302_7_1" dir="s" state="M"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_8_0" dir="r" state="M"/>
    <connection from="-5" to="7" fromLane="0" toLane="0" via=":1_9_0" dir="s" state="M"/>
    <connection from="-5" to="7" fromLane="1" toLane="1" via=":1_9_1" dir="s" state="M"/>
    <connection from="-5" to="15" fromLane="1" toLane="1" via=":1_11_0" dir="l" state="m"/>
    <connection from="-50" to="-20" fromLane="0" toLane="0" via=":19_0_0" dir="r" state="m"/>
    <connection from="-50" to="46" fromLane="0" toLane="0" via=":19_1_0" dir="L" state="m"/>
    <connection from="-50" to="46" fromLane="1" toLane="1" via=":19_1_1" dir="L" state="m"/>
    <connection from="-50" to="48" fromLane="1" toLane="1" via=":19_3_0" dir="l" state="m"/>
    <connection from="-508" to="510" fromLane="0" toLane="0" via=":339_0_0" dir="r" state="m"/>
    <connection from="-508" to="-340" fromLane="1" toLane="1" via=":339_1_0" dir="l" state="m"/>
    <connection from="-51" to="-22" fromLane="0" toLane="0" via=":21_5_0" dir="r" state="M"/>
    <connection from="-51" to="52" fromLane="0" toLane="0" via=":21_6_0" dir="R" state="M"/>
    <connection from="-51" to="52" fromLane="1" toLane="1" via=":21_6_1" dir="R" state="M"/>
    <connection from="-510" to="-340" fromLane="0" toLane="0" via=":339_5_0" dir="L" state="M"/>
    <connection from="-510" to="-340" fromLane="1" toLane="1" via=":339_5_1" dir="L" state="M"/>
    <connection from="-510" to="508" fromLane="1" toLane="1" via=":339_7_0" dir="l" state="m"/>
    <connection from="-52" to="51" fromLane="0" toLane="0" via=":21_0_0" dir="L" state="M"/>
    <connection from="-52" to="51" fromLane="1" toLane="1" via=":21_0_1" dir="L" state="M"/>
    <connection from="-52" to="-22" fromLane="1" toLane="1" via=":21_2_0" dir="l" state="m"/>
    <connection from="-53" to="-36" fromLane="0" toLane="0" via=":35_5_0" dir="r" state="M"/>
    <connection from="-53" to="-51" fromLane="0" toLane="0" via=":35_6_0" dir="s" state="M"/>
    <connection from="-53" to="-51" fromLane="1" toLane="1" via=":35_6_1" dir="s" state="M"/>
    <connection from="-55" to="-42" fromLane="0" toLane="0" via=":41_0_0" dir="r" state="m"/>
    <connection from="-55" to="-53" fromLane="0" toLane="0" via=":41_1_0" dir="L" state="m"/>
    <connection from="-55" to="-53" fromLane="1" toLane="1" via=":41_1_1" dir="L" state="m"/>
    <connection from="-55" to="57" fromLane="1" toLane="1" via=":41_3_0" dir="l" state="m"/>
    <connection from="-57" to="55" fromLane="0" toLane="0" via=":41_4_0" dir="r" state="M"/>
    <connection from="-57" to="-42" fromLane="0" toLane="0" via=":41_5_0" dir="s" state="M"/>
    <connection from="-57" to="-42" fromLane="1" toLane="1" via=":41_5_1" dir="s" state="M"/>
    <connection from="-57" to="-53" fromLane="1" toLane="1" via=":41_7_0" dir="l" state="m"/>
    <connection from="-60" to="-46" fromLane="0" toLane="0" via=":45_5_0" dir="r" state="m"/>
    <connection from="-60" to="94" fromLane="0" toLane="0" via=":45_6_0" dir="s" state="m"/>
    <connection from="-60" to="64" fromLane="0" toLane="0" via=":45_7_0" dir="L" state="m"/>
    <connection from="-60" to="64" fromLane="1" toLane="1" via=":45_7_1" dir="L" state="m"/>
    <connection from="-60" to="88" fromLane="1" toLane="1" via=":45_9_0" dir="l" state="m"/>
    <connection from="-613" to="-489" fromLane="0" toLane="0" via=":488_3_0" dir="r" state="m"/>
    <connection from="-613" to="615" fromLane="1" toLane="1" via=":488_4_0" dir="l" state="m"/>
    <connection from="-615" to="613" fromLane="0" toLane="0" via=":488_5_0" dir="r" state="M"/>
    <connection from="-615" to="-489" fromLane="0" toLane="0" via=":488_6_0" dir="R" state="M"/>
    <connection from="-615" to="-489" fromLane="1" toLane="1" via=":488_6_1" dir="R" state="M"/>
    <connection from="-623" to="-493" fromLane="0" toLane="0" via=":492_5_0" dir="r" state="M"/>
    <connection from="-623" to="627" fromLane="0" toLane="0" via=":492_6_0" dir="s" state="M"/>
    <connection from="-623" to="627" fromLane="1" toLane="1" via=":492_6_1" dir="s" state="M"/>
    <connection from="-627" to="623" fromLane="0" toLane="0" via=":492_0_0" dir="s" state="M"/>
    <connection from="-627" to="623" fromLane="1" toLane="1" via=":492_0_1" dir="s" state="M"/>
    <connection from="-627" to="-493" fromLane="1" toLane="1" via=":492_2_0" dir="l" state="m"/>
    <connection from="-639" to="-508" fromLane="0" toLane="0" via=":507_5_0" dir="r" state="M"/>
    <connection from="-639" to="640" fromLane="0" toLane="0" via=":507_6_0" dir="s" state="M"/>
    <connection from="-639" to="640" fromLane="1" toLane="1" via=":507_6_1" dir="s" state="M"/>
    <connection from="-64" to="88" fromLane="0" toLane="0" via=":45_15_0" dir="r" state="M"/>
    <connection from="-64" to="60" fromLane="0" toLane="0" via=":45_16_0" dir="R" state="M"/>
    <connection from="-64" to="-46" fromLane="0" toLane="0" via=":45_17_0" dir="s" state="M"/>
    <connection from="-64" to="-46" fromLane="1" toLane="1" via=":45_17_1" dir="s" state="M"/>
    <connection from="-64" to="94" fromLane="1" toLane="1" via=":45_19_0" dir="l" state="m"/>
    <connection from="-640" to="639" fromLane="0" toLane="0" via=":507_0_0" dir="s" state="M"/>
    <connection from="-640" to="639" fromLane="1" toLane="1" via=":507_0_1" dir="s" state="M"/>
    <connection from="-640" to="-508" fromLane="1" toLane="1" via=":507_2_0" dir="l" state="m"/>
    <connection from="-642" to="-510" fromLane="0" toLane="0" via=":509_5_0" dir="s" state="M"/>
    <connection from="-642" to="-510" fromLane="1" toLane="1" via=":509_5_1" dir="s" state="M"/>
    <connection from="-642" to="-639" fromLane="1" toLane="1" via=":509_7_0" dir="l" state="m"/>
    <connection from="-645" to="651" fromLane="0" toLane="0" via=":614_15_0" dir="r" state="m"/>
    <connection from="-645" to="-615" fromLane="0" toLane="0" via=":614_16_0" dir="s" state="m"/>
    <connection from="-645" to="679" fromLane="0" toLane="0" via=":614_17_0" dir="L" state="m"/>
    <connection from="-645" to="679" fromLane="1" toLane="1" via=":614_17_1" dir="L" state="m"/>
    <connection from="-645" to="675" fromLane="1" toLane="1" via=":614_19_0" dir="l" state="m"/>
    <connection from="-651" to="-615" fromLane="0" toLane="0" via=":614_10_0" dir="r" state="M"/>
    <connection from="-651" to="679" fromLane="0" toLane="0" via=":614_11_0" dir="s" state="M"/>
    <connection from="-651" to="679" fromLane="1" toLane="1" via=":614_11_1" dir="s" state="M"/>
    <connection from="-651" to="675" fromLane="1" toLane="1" via=":614_13_0" dir="L" state="m"/>
    <connection from="-651" to="645" fromLane="1" toLane="1" via=":614_14_0" dir="l" state="m"/>
    <connection from="-675" to="645" fromLane="0" toLane="0" via=":614_20_0" dir="r" state="m"/>
    <connection from="-675" to="651" fromLane="0" toLane="0" via=":614_21_0" dir="s" state="m"/>
    <connection from="-675" to="651" fromLane="1" toLane="1" via=":614_21_1" dir="s" state="m"/>
    <connection from="-675" to="-615" fromLane="1" toLane="1" via=":614_23_0" dir="L" state="m"/>
    <connection from="-675" to="679" fromLane="1" toLane="1" via=":614_24_0" dir="l" state="m"/>
    <connection from="-679" to="675" fromLane="0" toLane="0" via=":614_0_0" dir="r" state="M"/>
    <connection from="-679" to="645" fromLane="0" toLane="0" via=":614_1_0" dir="R" state="M"/>
    <connection from="-679" to="651" fromLane="0" toLane="0" via=":614_2_0" dir="s" state="M"/>
    <connection from="-679" to="651" fromLane="1" toLane="1" via=":614_2_1" dir="s" state="M"/>
    <connection from="-679" to="-615" fromLane="1" toLane="1" via=":614_4_0" dir="l" state="m"/>
    <connection from="-681" to="729" fromLane="0" toLane="0" via=":622_5_0" dir="s" state="M"/>
    <connection from="-681" to="729" fromLane="1" toLane="1" via=":622_5_1" dir="s" state="M"/>
    <connection from="-681" to="-623" fromLane="1" toLane="1" via=":622_7_0" dir="l" state="m"/>
    <connection from="-7" to="15" fromLane="0" toLane="0" via=":1_0_0" dir="r" state="M"/>
    <connection from="-7" to="5" fromLane="0" toLane="0" via=":1_1_0" dir="s" state="M"/>
    <connection from="-7" to="5" fromLane="1" toLane="1" via=":1_1_1" dir="s" state="M"/>
    <connection from="-7" to="3" fromLane="1" toLane="1" via=":1_3_0" dir="l" state="m"/>
    <connection from="-729" to="-623" fromLane="0" toLane="0" via=":622_2_0" dir="r" state="M"/>
    <connection from="-729" to="681" fromLane="0" toLane="0" via=":622_3_0" dir="s" state="M"/>
    <connection from="-729" to="681" fromLane="1" toLane="1" via=":622_3_1" dir="s" state="M"/>
    <connection from="-835" to="-305" fromLane="0" toLane="0" via=":304_0_0" dir="r" state="M"/>
    <connection from="-835" to="-305" fromLane="1" toLane="1" via=":304_0_1" dir="r" state="M"/>
    <connection from="-846" to="-334" fromLane="0" toLane="0" via=":333_0_0" dir="s" state="M"/>
    <connection from="-846" to="-334" fromLane="1" toLane="1" via=":333_0_1" dir="s" state="M"/>
    <connection from="-855" to="866" fromLane="0" toLane="0" via=":641_0_0" dir="r" state="m"/>
    <connection from="-855" to="856" fromLane="0" toLane="0" via=":641_1_0" dir="R" state="m"/>
    <connection from="-855" to="-642" fromLane="0" toLane="0" via=":641_2_0" dir="s" state="m"/>
    <connection from="-855" to="-642" fromLane="1" toLane="1" via=":641_2_1" dir="s" state="m"/>
    <connection from="-855" to="874" fromLane="1" toLane="1" via=":641_4_0" dir="l" state="m"/>
    <connection from="-856" to="-642" fromLane="0" toLane="0" via=":641_15_0" dir="r" state="M"/>
    <connection from="-856" to="874" fromLane="0" toLane="0" via=":641_16_0" dir="s" state="M"/>
    <connection from="-856" to="874" fromLane="1" toLane="1" via=":641_16_1" dir="s" state="M"/>
    <connection from="-856" to="855" fromLane="1" toLane="1" via=":641_18_0" dir="L" state="m"/>
    <connection from="-856" to="866" fromLane="1" toLane="1" via=":641_19_0" dir="l" state="m"/>
    <connection from="-866" to="856" fromLane="0" toLane="0" via=":641_20_0" dir="r" state="m"/>
    <connection from="-866" to="-642" fromLane="0" toLane="0" via=":641_21_0" dir="s" state="m"/>
    <connection from="-866" to="874" fromLane="0" toLane="0" via=":641_22_0" dir="L" state="m"/>
    <connection from="-866" to="874" fromLane="1" toLane="1" via=":641_22_1" dir="L" state="m"/>
    <connection from="-866" to="855" fromLane="1" toLane="1" via=":641_24_0" dir="l" state="m"/>
    <connection from="-874" to="855" fromLane="0" toLane="0" via=":641_5_0" dir="r" state="M"/>
    <connection from="-874" to="866" fromLane="0" toLane="0" via=":641_6_0" dir="R" state="M"/>
    <connection from="-874" to="856" fromLane="0" toLane="0" via=":641_7_0" dir="s" state="M"/>
    <connection from="-874" to="856" fromLane="1" toLane="1" via=":641_7_1" dir="s" state="M"/>
    <connection from="-874" to="-642" fromLane="1" toLane="1" via=":641_9_0" dir="l" state="m"/>
    <connection from="-875" to="-473" fromLane="0" toLane="0" via=":472_5_0" dir="r" state="M"/>
    <connection from="-875" to="-613" fromLane="0" toLane="0" via=":472_6_0" dir="s" state="M"/>
    <connection from="-875" to="-613" fromLane="1" toLane="1" via=":472_6_1" dir="s" state="M"/>
    <connection from="-879" to="881" fromLane="0" toLane="0" via=":678_4_0" dir="r" state="m"/>
    <connection from="-879" to="889" fromLane="0" toLane="0" via=":678_5_0" dir="s" state="m"/>
    <connection from="-879" to="889" fromLane="1" toLane="1" via=":678_5_1" dir="s" state="m"/>
    <connection from="-879" to="-679" fromLane="1" toLane="1" via=":678_7_0" dir="l" state="m"/>
    <connection from="-88" to="60" fromLane="0" toLane="0" via=":45_10_0" dir="r" state="m"/>
    <connection from="-88" to="-46" fromLane="0" toLane="0" via=":45_11_0" dir="R" state="m"/>
    <connection from="-88" to="94" fromLane="0" toLane="0" via=":45_12_0" dir="s" state="m"/>
    <connection from="-88" to="94" fromLane="1" toLane="1" via=":45_12_1" dir="s" state="m"/>
    <connection from="-88" to="64" fromLane="1" toLane="1" via=":45_14_0" dir="l" state="m"/>
    <connection from="-881" to="889" fromLane="0" toLane="0" via=":678_0_0" dir="r" state="M"/>
    <connection from="-881" to="-679" fromLane="0" toLane="0" via=":678_1_0" dir="s" state="M"/>
    <connection from="-881" to="-679" fromLane="1" toLane="1" via=":678_1_1" dir="s" state="M"/>
    <connection from="-881" to="879" fromLane="1" toLane="1" via=":678_3_0" dir="l" state="m"/>
    <connection from="-889" to="-679" fromLane="0" toLane="0" via=":678_12_0" dir="r" state="m"/>
    <connection from="-889" to="879" fromLane="0" toLane="0" via=":678_13_0" dir="s" state="m"/>
    <connection from="-889" to="879" fromLane="1" toLane="1" via=":678_13_1" dir="s" state="m"/>
    <connection from="-889" to="881" fromLane="1" toLane="1" via=":678_15_0" dir="l" state="m"/>
    <connection from="-94" to="64" fromLane="0" toLane="0" via=":45_20_0" dir="r" state="m"/>
    <connection from="-94" to="88" fromLane="0" toLane="0" via=":45_21_0" dir="s" state="m"/>
    <connection from="-94" to="88" fromLane="1" toLane="1" via=":45_21_1" dir="s" state="m"/>
    <connection from="-94" to="60" fromLane="1" toLane="1" via=":45_23_0" dir="L" state="m"/>
    <connection from="-94" to="-46" fromLane="1" toLane="1" via=":45_24_0" dir="l" state="m"/>
    <connection from="-97" to="99" fromLane="0" toLane="0" via=":54_4_0" dir="r" state="m"/>
    <connection from="-97" to="103" fromLane="0" toLane="0" via=":54_5_0" dir="s" state="m"/>
    <connection from="-97" to="103" fromLane="1" toLane="1" via=":54_5_1" dir="s" state="m"/>
    <connection from="-97" to="-55" fromLane="1" toLane="1" via=":54_7_0" dir="l" state="m"/>
    <connection from="-99" to="103" fromLane="0" toLane="0" via=":54_0_0" dir="r" state="M"/>
    <connection from="-99" to="-55" fromLane="0" toLane="0" via=":54_1_0" dir="s" state="M"/>
    <connection from="-99" to="-55" fromLane="1" toLane="1" via=":54_1_1" dir="s" state="M"/>
    <connection from="-99" to="97" fromLane="1" toLane="1" via=":54_3_0" dir="l" state="m"/>
    <connection from="-994" to="-846" fromLane="0" toLane="0" via=":834_0_0" dir="r" state="M"/>
    <connection from="-994" to="-835" fromLane="0" toLane="0" via=":834_1_0" dir="s" state="M"/>
    <connection from="-994" to="-835" fromLane="1" toLane="1" via=":834_1_1" dir="s" state="M"/>
    <connection from="1007" to="-627" fromLane="0" toLane="0" via=":626_0_0" dir="s" state="M"/>
    <connection from="1007" to="-627" fromLane="1" toLane="1" via=":626_0_1" dir="s" state="M"/>
    <connection from="1007" to="-856" fromLane="1" toLane="1" via=":626_2_0" dir="l" state="m"/>
    <connection from="1012" to="-889" fromLane="0" toLane="0" via=":888_2_0" dir="r" state="M"/>
    <connection from="1012" to="-889" fromLane="1" toLane="1" via=":888_2_1" dir="r" state="M"/>
    <connection from="1013" to="-645" fromLane="0" toLane="0" via=":644_0_0" dir="l" state="M"/>
    <connection from="1013" to="-645" fromLane="1" toLane="1" via=":644_0_1" dir="l" state="M"/>
    <connection from="103" to="303" fromLane="0" toLane="0" via=":102_0_0" dir="R" state="M"/>
    <connection from="103" to="291" fromLane="0" toLane="0" via=":102_1_0" dir="s" state="M"/>
    <connection from="103" to="291" fromLane="1" toLane="1" via=":102_1_1" dir="s" state="M"/>
    <connection from="107" to="109" fromLane="0" toLane="0" via=":87_3_0" dir="L" state="M"/>
    <connection from="107" to="109" fromLane="1" toLane="1" via=":87_3_1" dir="L" state="M"/>
    <connection from="107" to="-88" fromLane="1" toLane="1" via=":87_5_0" dir="l" state="m"/>
    <connection from="109" to="-48" fromLane="0" toLane="0" via=":47_0_0" dir="L" state="M"/>
    <connection from="109" to="-48" fromLane="1" toLane="1" via=":47_0_1" dir="L" state="M"/>
    <connection from="109" to="-60" fromLane="1" toLane="1" via=":47_2_0" dir="l" state="m"/>
    <connection from="111" to="320" fromLane="0" toLane="0" via=":110_0_0" dir="l" state="M"/>
    <connection from="111" to="320" fromLane="1" toLane="1" via=":110_0_1" dir="l" state="M"/>
    <connection from="125" to="-320" fromLane="0" toLane="0" via=":124_0_0" dir="r" state="m"/>
    <connection from="125" to="-309" fromLane="1" toLane="1" via=":124_1_0" dir="l" state="m"/>
    <connection from="15" to="42" fromLane="0" toLane="0" via=":14_3_0" dir="r" state="m"/>
    <connection from="15" to="-17" fromLane="1" toLane="1" via=":14_4_0" dir="l" state="m"/>
    <connection from="17" to="-15" fromLane="0" toLane="0" via=":14_5_0" dir="r" state="M"/>
    <connection from="17" to="42" fromLane="0" toLane="0" via=":14_6_0" dir="s" state="M"/>
    <connection from="17" to="42" fromLane="1" toLane="1" via=":14_6_1" dir="s" state="M"/>
    <connection from="183" to="323" fromLane="0" toLane="0" via=":182_0_0" dir="s" state="M"/>
    <connection from="183" to="323" fromLane="1" toLane="1" via=":182_0_1" dir="s" state="M"/>
    <connection from="20" to="46" fromLane="0" toLane="0" via=":19_12_0" dir="r" state="M"/>
    <connection from="20" to="48" fromLane="0" toLane="0" via=":19_13_0" dir="s" state="M"/>
    <connection from="20" to="48" fromLane="1" toLane="1" via=":19_13_1" dir="s" state="M"/>
    <connection from="20" to="50" fromLane="1" toLane="1" via=":19_15_0" dir="l" state="m"/>
    <connection from="22" to="52" fromLane="0" toLane="0" via=":21_3_0" dir="r" state="m"/>
    <connection from="22" to="51" fromLane="1" toLane="1" via=":21_4_0" dir="l" state="m"/>
    <connection from="291" to="341" fromLane="0" toLane="0" via=":290_0_0" dir="r" state="m"/>
    <connection from="291" to="357" fromLane="0" toLane="0" via=":290_1_0" dir="s" state="m"/>
    <connection from="291" to="357" fromLane="1" toLane="1" via=":290_1_1" dir="s" state="m"/>
    <connection from="291" to="-307" fromLane="1" toLane="1" via=":290_3_0" dir="l" state="m"/>
    <connection from="3" to="-323" fromLane="0" toLane="0" via=":2_0_0" dir="l" state="M"/>
    <connection from="3" to="-323" fromLane="1" toLane="1" via=":2_0_1" dir="l" state="M"/>
    <connection from="303" to="493" fromLane="0" toLane="0" via=":302_0_0" dir="s" state="M"/>
    <connection from="303" to="493" fromLane="1" toLane="1" via=":302_0_1" dir="s" state="M"/>
    <connection from="303" to="-341" fromLane="1" toLane="1" via=":302_2_0" dir="l" state="m"/>
    <connection from="305" to="835" fromLane="0" toLane="0" via=":304_2_0" dir="l" state="M"/>
    <connection from="305" to="835" fromLane="1" toLane="1" via=":304_2_1" dir="l" state="M"/>
    <connection from="307" to="-291" fromLane="0" toLane="0" via=":290_4_0" dir="r" state="M"/>
    <connection from="307" to="341" fromLane="0" toLane="0" via=":290_5_0" dir="s" state="M"/>
    <connection from="307" to="341" fromLane="1" toLane="1" via=":290_5_1" dir="s" state="M"/>
    <connection from="307" to="357" fromLane="1" toLane="1" via=":290_7_0" dir="l" state="m"/>
    <connection from="309" to="-125" fromLane="0" toLane="0" via=":124_2_0" dir="r" state="M"/>
    <connection from="309" to="-320" fromLane="0" toLane="0" via=":124_3_0" dir="s" state="M"/>
    <connection from="309" to="-320" fromLane="1" toLane="1" via=":124_3_1" dir="s" state="M"/>
    <connection from="320" to="-309" fromLane="0" toLane="0" via=":124_5_0" dir="s" state="M"/>
    <connection from="320" to="-309" fromLane="1" toLane="1" via=":124_5_1" dir="s" state="M"/>
    <connection from="320" to="-125" fromLane="1" toLane="1" via=":124_7_0" dir="l" state="m"/>
    <connection from="323" to="-3" fromLane="0" toLane="0" via=":2_2_0" dir="r" state="M"/>
    <connection from="323" to="-3" fromLane="1" toLane="1" via=":2_2_1" dir="r" state="M"/>
    <connection from="328" to="-640" fromLane="0" toLane="0" via=":327_0_0" dir="l" state="M"/>
    <connection from="328" to="-640" fromLane="1" toLane="1" via=":327_0_1" dir="l" state="M"/>
    <connection from="334" to="846" fromLane="0" toLane="0" via=":333_2_0" dir="s" state="M"/>
    <connection from="334" to="846" fromLane="1" toLane="1" via=":333_2_1" dir="s" state="M"/>
    <connection from="340" to="508" fromLane="0" toLane="0" via=":339_2_0" dir="r" state="M"/>
    <connection from="340" to="510" fromLane="0" toLane="0" via=":339_3_0" dir="R" state="M"/>
    <connection from="340" to="510" fromLane="1" toLane="1" via=":339_3_1" dir="R" state="M"/>
    <connection from="341" to="-303" fromLane="0" toLane="0" via=":302_3_0" dir="r" state="m"/>
    <connection from="341" to="493" fromLane="0" toLane="0" via=":302_4_0" dir="s" state="m"/>
    <connection from="341" to="493" fromLane="1" toLane="1" via=":302_4_1" dir="s" state="m"/>
    <connection from="357" to="489" fromLane="0" toLane="0" via=":356_0_0" dir="r" state="M"/>
    <connection from="357" to="473" fromLane="0" toLane="0" via=":356_1_0" dir="s" state="M"/>
    <connection from="357" to="473" fromLane="1" toLane="1" via=":356_1_1" dir="s" state="M"/>
    <connection from="36" to="-51" fromLane="0" toLane="0" via=":35_3_0" dir="r" state="m"/>
    <connection from="36" to="53" fromLane="1" toLane="1" via=":35_4_0" dir="l" state="m"/>
    <connection from="42" to="-53" fromLane="0" toLane="0" via=":41_12_0" dir="r" state="M"/>
    <connection from="42" to="57" fromLane="0" toLane="0" via=":41_13_0" dir="s" state="M"/>
    <connection from="42" to="57" fromLane="1" toLane="1" via=":41_13_1" dir="s" state="M"/>
    <connection from="42" to="55" fromLane="1" toLane="1" via=":41_15_0" dir="l" state="m"/>
    <connection from="46" to="94" fromLane="0" toLane="0" via=":45_0_0" dir="r" state="M"/>
    <connection from="46" to="64" fromLane="0" toLane="0" via=":45_1_0" dir="s" state="M"/>
    <connection from="46" to="64" fromLane="1" toLane="1" via=":45_1_1" dir="s" state="M"/>
    <connection from="46" to="88" fromLane="1" toLane="1" via=":45_3_0" dir="L" state="m"/>
    <connection from="46" to="60" fromLane="1" toLane="1" via=":45_4_0" dir="l" state="m"/>
    <connection from="473" to="-613" fromLane="0" toLane="0" via=":472_3_0" dir="r" state="m"/>
    <connection from="473" to="875" fromLane="1" toLane="1" via=":472_4_0" dir="l" state="m"/>
    <connection from="48" to="-60" fromLane="0" toLane="0" via=":47_5_0" dir="r" state="M"/>
    <connection from="48" to="-109" fromLane="0" toLane="0" via=":47_6_0" dir="R" state="M"/>
    <connection from="48" to="-109" fromLane="1" toLane="1" via=":47_6_1" dir="R" state="M"/>
    <connection from="489" to="615" fromLane="0" toLane="0" via=":488_0_0" dir="L" state="M"/>
    <connection from="489" to="615" fromLane="1" toLane="1" via=":488_0_1" dir="L" state="M"/>
    <connection from="489" to="613" fromLane="1" toLane="1" via=":488_2_0" dir="l" state="m"/>
    <connection from="493" to="627" fromLane="0" toLane="0" via=":492_3_0" dir="r" state="m"/>
    <connection from="493" to="623" fromLane="1" toLane="1" via=":492_4_0" dir="l" state="m"/>
    <connection from="5" to="17" fromLane="0" toLane="0" via=":4_5_0" dir="r" state="M"/>
    <connection from="5" to="307" fromLane="0" toLane="0" via=":4_6_0" dir="R" state="M"/>
    <connection from="5" to="307" fromLane="1" toLane="1" via=":4_6_1" dir="R" state="M"/>
    <connection from="50" to="-52" fromLane="0" toLane="0" via=":49_2_0" dir="l" state="M"/>
    <connection from="50" to="-52" fromLane="1" toLane="1" via=":49_2_1" dir="l" state="M"/>
    <connection from="508" to="640" fromLane="0" toLane="0" via=":507_3_0" dir="r" state="m"/>
    <connection from="508" to="639" fromLane="1" toLane="1" via=":507_4_0" dir="l" state="m"/>
    <connection from="51" to="53" fromLane="0" toLane="0" via=":35_0_0" dir="s" state="M"/>
    <connection from="51" to="53" fromLane="1" toLane="1" via=":35_0_1" dir="s" state="M"/>
    <connection from="51" to="-36" fromLane="1" toLane="1" via=":35_2_0" dir="l" state="m"/>
    <connection from="510" to="-639" fromLane="0" toLane="0" via=":509_2_0" dir="r" state="M"/>
    <connection from="510" to="642" fromLane="0" toLane="0" via=":509_3_0" dir="s" state="M"/>
    <connection from="510" to="642" fromLane="1" toLane="1" via=":509_3_1" dir="s" state="M"/>
    <connection from="52" to="-50" fromLane="0" toLane="0" via=":49_0_0" dir="r" state="M"/>
    <connection from="52" to="-50" fromLane="1" toLane="1" via=":49_0_1" dir="r" state="M"/>
    <connection from="53" to="57" fromLane="0" toLane="0" via=":41_8_0" dir="r" state="m"/>
    <connection from="53" to="55" fromLane="0" toLane="0" via=":41_9_0" dir="R" state="m"/>
    <connection from="53" to="55" fromLane="1" toLane="1" via=":41_9_1" dir="R" state="m"/>
    <connection from="53" to="-42" fromLane="1" toLane="1" via=":41_11_0" dir="l" state="m"/>
    <connection from="55" to="97" fromLane="0" toLane="0" via=":54_8_0" dir="r" state="M"/>
    <connection from="55" to="99" fromLane="0" toLane="0" via=":54_9_0" dir="s" state="M"/>
    <connection from="55" to="99" fromLane="1" toLane="1" via=":54_9_1" dir="s" state="M"/>
    <connection from="55" to="103" fromLane="1" toLane="1" via=":54_11_0" dir="l" state="m"/>
    <connection from="57" to="305" fromLane="0" toLane="0" via=":56_3_0" dir="s" state="m"/>
    <connection from="57" to="305" fromLane="1" toLane="1" via=":56_3_1" dir="s" state="m"/>
    <connection from="57" to="-97" fromLane="1" toLane="1" via=":56_5_0" dir="l" state="m"/>
    <connection from="60" to="-109" fromLane="0" toLane="0" via=":47_3_0" dir="r" state="m"/>
    <connection from="60" to="-48" fromLane="1" toLane="1" via=":47_4_0" dir="l" state="m"/>
    <connection from="613" to="875" fromLane="0" toLane="0" via=":472_0_0" dir="s" state="M"/>
    <connection from="613" to="875" fromLane="1" toLane="1" via=":472_0_1" dir="s" state="M"/>
    <connection from="613" to="-473" fromLane="1" toLane="1" via=":472_2_0" dir="l" state="m"/>
    <connection from="615" to="679" fromLane="0" toLane="0" via=":614_5_0" dir="r" state="m"/>
    <connection from="615" to="675" fromLane="0" toLane="0" via=":614_6_0" dir="R" state="m"/>
    <connection from="615" to="645" fromLane="0" toLane="0" via=":614_7_0" dir="s" state="m"/>
    <connection from="615" to="645" fromLane="1" toLane="1" via=":614_7_1" dir="s" state="m"/>
    <connection from="615" to="651" fromLane="1" toLane="1" via=":614_9_0" dir="l" state="m"/>
    <connection from="623" to="681" fromLane="0" toLane="0" via=":622_0_0" dir="r" state="m"/>
    <connection from="623" to="729" fromLane="1" toLane="1" via=":622_1_0" dir="l" state="m"/>
    <connection from="627" to="-856" fromLane="0" toLane="0" via=":626_5_0" dir="r" state="M"/>
    <connection from="627" to="-1007" fromLane="0" toLane="0" via=":626_6_0" dir="s" state="M"/>
    <connection from="627" to="-1007" fromLane="1" toLane="1" via=":626_6_1" dir="s" state="M"/>
    <connection from="639" to="642" fromLane="0" toLane="0" via=":509_0_0" dir="r" state="m"/>
    <connection from="639" to="-510" fromLane="1" toLane="1" via=":509_1_0" dir="l" state="m"/>
    <connection from="64" to="309" fromLane="0" toLane="0" via=":63_0_0" dir="r" state="M"/>
    <connection from="64" to="319" fromLane="0" toLane="0" via=":63_1_0" dir="s" state="M"/>
    <connection from="64" to="319" fromLane="1" toLane="1" via=":63_1_1" dir="s" state="M"/>
    <connection from="64" to="107" fromLane="1" toLane="1" via=":63_3_0" dir="l" state="m"/>
    <connection from="640" to="-328" fromLane="0" toLane="0" via=":327_2_0" dir="r" state="M"/>
    <connection from="640" to="-328" fromLane="1" toLane="1" via=":327_2_1" dir="r" state="M"/>
    <connection from="642" to="874" fromLane="0" toLane="0" via=":641_10_0" dir="r" state="m"/>
    <connection from="642" to="855" fromLane="0" toLane="0" via=":641_11_0" dir="s" state="m"/>
    <connection from="642" to="855" fromLane="1" toLane="1" via=":641_11_1" dir="s" state="m"/>
    <connection from="642" to="866" fromLane="1" toLane="1" via=":641_13_0" dir="L" state="m"/>
    <connection from="642" to="856" fromLane="1" toLane="1" via=":641_14_0" dir="l" state="m"/>
    <connection from="645" to="-1013" fromLane="0" toLane="0" via=":644_2_0" dir="r" state="M"/>
    <connection from="645" to="-1013" fromLane="1" toLane="1" via=":644_2_1" dir="r" state="M"/>
    <connection from="651" to="-875" fromLane="0" toLane="0" via=":650_2_0" dir="l" state="M"/>
    <connection from="651" to="-875" fromLane="1" toLane="1" via=":650_2_1" dir="l" state="M"/>
    <connection from="675" to="1012" fromLane="0" toLane="0" via=":674_0_0" dir="s" state="M"/>
    <connection from="675" to="1012" fromLane="1" toLane="1" via=":674_0_1" dir="s" state="M"/>
    <connection from="675" to="1067" fromLane="1" toLane="1" via=":674_2_0" dir="L" state="m"/>
    <connection from="675" to="1013" fromLane="1" toLane="1" via=":674_3_0" dir="l" state="m"/>
    <connection from="679" to="879" fromLane="0" toLane="0" via=":678_8_0" dir="r" state="M"/>
    <connection from="679" to="881" fromLane="0" toLane="0" via=":678_9_0" dir="s" state="M"/>
    <connection from="679" to="881" fromLane="1" toLane="1" via=":678_9_1" dir="s" state="M"/>
    <connection from="679" to="889" fromLane="1" toLane="1" via=":678_11_0" dir="l" state="m"/>
    <connection from="681" to="-879" fromLane="0" toLane="0" via=":680_0_0" dir="l" state="M"/>
    <connection from="681" to="-879" fromLane="1" toLane="1" via=":680_0_1" dir="l" state="M"/>
    <connection from="7" to="20" fromLane="0" toLane="0" via=":6_12_0" dir="s" state="M"/>
    <connection from="7" to="20" fromLane="1" toLane="1" via=":6_12_1" dir="s" state="M"/>
    <connection from="7" to="22" fromLane="1" toLane="1" via=":6_14_0" dir="L" state="m"/>
    <connection from="7" to="36" fromLane="1" toLane="1" via=":6_15_0" dir="l" state="m"/>
    <connection from="835" to="994" fromLane="0" toLane="0" via=":834_3_0" dir="s" state="M"/>
    <connection from="835" to="994" fromLane="1" toLane="1" via=":834_3_1" dir="s" state="M"/>
    <connection from="835" to="-846" fromLane="1" toLane="1" via=":834_5_0" dir="l" state="m"/>
    <connection from="846" to="-835" fromLane="0" toLane="0" via=":834_6_0" dir="r" state="m"/>
    <connection from="846" to="994" fromLane="1" toLane="1" via=":834_7_0" dir="l" state="m"/>
    <connection from="856" to="-1007" fromLane="0" toLane="0" via=":626_3_0" dir="r" state="m"/>
    <connection from="856" to="-627" fromLane="1" toLane="1" via=":626_4_0" dir="l" state="m"/>
    <connection from="866" to="1007" fromLane="0" toLane="0" via=":865_0_0" dir="l" state="M"/>
    <connection from="866" to="1007" fromLane="1" toLane="1" via=":865_0_1" dir="l" state="M"/>
    <connection from="875" to="-651" fromLane="0" toLane="0" via=":650_0_0" dir="r" state="M"/>
    <connection from="875" to="-651" fromLane="1" toLane="1" via=":650_0_1" dir="r" state="M"/>
    <connection from="879" to="-681" fromLane="0" toLane="0" via=":680_2_0" dir="r" state="M"/>
    <connection from="879" to="-681" fromLane="1" toLane="1" via=":680_2_1" dir="r" state="M"/>
    <connection from="88" to="-107" fromLane="0" toLane="0" via=":87_6_0" dir="r" state="m"/>
    <connection from="88" to="109" fromLane="1" toLane="1" via=":87_7_0" dir="l" state="m"/>
    <connection from="889" to="-1012" fromLane="0" toLane="0" via=":888_0_0" dir="l" state="M"/>
    <connection from="889" to="-1012" fromLane="1" toLane="1" via=":888_0_1" dir="l" state="M"/>
    <connection from="94" to="183" fromLane="0" toLane="0" via=":93_0_0" dir="s" state="M"/>
    <connection from="94" to="183" fromLane="1" toLane="1" via=":93_0_1" dir="s" state="M"/>
    <connection from="94" to="111" fromLane="1" toLane="1" via=":93_2_0" dir="L" state="m"/>
    <connection from="94" to="125" fromLane="1" toLane="1" via=":93_3_0" dir="l" state="m"/>
    <connection from="97" to="-57" fromLane="0" toLane="0" via=":56_6_0" dir="r" state="M"/>
    <connection from="97" to="305" fromLane="0" toLane="0" via=":56_7_0" dir="s" state="M"/>
    <connection from="97" to="305" fromLane="1" toLane="1" via=":56_7_1" dir="s" state="M"/>
    <connection from="99" to="334" fromLane="0" toLane="0" via=":98_8_0" dir="r" state="m"/>
    <connection from="99" to="328" fromLane="0" toLane="0" via=":98_9_0" dir="s" state="m"/>
    <connection from="99" to="328" fromLane="1" toLane="1" via=":98_9_1" dir="s" state="m"/>
    <connection from="99" to="340" fromLane="1" toLane="1" via=":98_11_0" dir="l" state="m"/>

    <connection from=":1_0" to="15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_3" to="3" fromLane="0" toLane="1" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_4" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_5" to="15" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1_5" to="15" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":1_7" to="5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_9" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_9" to="7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="15" fromLane="0" toLane="1" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_12" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_13" to="3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1_13" to="3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":1_15" to="7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":102_0" to="303" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_1" to="291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_1" to="291" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":102_3" to="-103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_3" to="-103" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":102_5" to="303" fromLane="0" toLane="1" via=":102_9_0" dir="l" state="m"/>
    <connection from=":102_9" to="303" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":102_6" to="291" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_7" to="-103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_7" to="-103" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":110_0" to="320" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_0" to="320" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":110_2" to="-111" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_2" to="-111" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":124_0" to="-320" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_1" to="-309" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":124_2" to="-125" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_3" to="-320" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_3" to="-320" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":124_5" to="-309" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_5" to="-309" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":124_7" to="-125" fromLane="0" toLane="1" via=":124_8_0" dir="l" state="m"/>
    <connection from=":124_8" to="-125" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_0" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_0" to="-17" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":14_2" to="-15" fromLane="0" toLane="1" via=":14_8_0" dir="l" state="m"/>
    <connection from=":14_8" to="-15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_3" to="42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_4" to="-17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_5" to="-15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_6" to="42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_6" to="42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":182_0" to="323" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_0" to="323" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":182_2" to="-183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_2" to="-183" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_0" to="-20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_1" to="46" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":19_1" to="46" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":19_3" to="48" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_4" to="50" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_5" to="-20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_5" to="-20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_7" to="46" fromLane="0" toLane="1" via=":19_16_0" dir="l" state="m"/>
    <connection from=":19_16" to="46" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_8" to="48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_9" to="50" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":19_9" to="50" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":19_11" to="-20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_12" to="46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_13" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_13" to="48" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_15" to="50" fromLane="0" toLane="1" via=":19_17_0" dir="l" state="m"/>
    <connection from=":19_17" to="50" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_0" to="-323" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="-323" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":2_2" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_2" to="-3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":21_0" to="51" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":21_0" to="51" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":21_2" to="-22" fromLane="0" toLane="1" via=":21_8_0" dir="l" state="m"/>
    <connection from=":21_8" to="-22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":21_3" to="52" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_4" to="51" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":21_5" to="-22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_6" to="52" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":21_6" to="52" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":290_0" to="341" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_1" to="357" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_1" to="357" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":290_3" to="-307" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":290_4" to="-291" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_5" to="341" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_5" to="341" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":290_7" to="357" fromLane="0" toLane="1" via=":290_16_0" dir="l" state="m"/>
    <connection from=":290_16" to="357" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":290_8" to="-307" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_9" to="-291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_9" to="-291" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":290_11" to="341" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":290_12" to="357" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_13" to="-307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_13" to="-307" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":290_15" to="-291" fromLane="0" toLane="1" via=":290_17_0" dir="l" state="m"/>
    <connection from=":290_17" to="-291" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":302_0" to="493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_0" to="493" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":302_2" to="-341" fromLane="0" toLane="1" via=":302_9_0" dir="l" state="m"/>
    <connection from=":302_9" to="-341" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":302_3" to="-303" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":302_4" to="493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_4" to="493" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":302_6" to="-341" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":302_7" to="-303" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_7" to="-303" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":304_0" to="-305" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":304_0" to="-305" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":304_2" to="835" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":304_2" to="835" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":327_0" to="-640" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":327_0" to="-640" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":327_2" to="-328" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":327_2" to="-328" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":333_0" to="-334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":333_0" to="-334" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":333_2" to="846" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":333_2" to="846" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":339_0" to="510" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":339_1" to="-340" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":339_2" to="508" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":339_3" to="510" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":339_3" to="510" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":339_5" to="-340" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":339_5" to="-340" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":339_7" to="508" fromLane="0" toLane="1" via=":339_8_0" dir="l" state="m"/>
    <connection from=":339_8" to="508" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35_0" to="53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35_0" to="53" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35_2" to="-36" fromLane="0" toLane="1" via=":35_8_0" dir="l" state="m"/>
    <connection from=":35_8" to="-36" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35_3" to="-51" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35_4" to="53" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35_5" to="-36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35_6" to="-51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35_6" to="-51" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":356_0" to="489" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":356_1" to="473" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":356_1" to="473" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":356_3" to="-357" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":356_3" to="-357" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":356_5" to="489" fromLane="0" toLane="1" via=":356_8_0" dir="l" state="m"/>
    <connection from=":356_8" to="489" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":356_6" to="473" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":356_7" to="-357" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_0" to="-5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_0" to="-5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":4_2" to="17" fromLane="0" toLane="1" via=":4_8_0" dir="l" state="m"/>
    <connection from=":4_8" to="17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_3" to="307" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_4" to="-5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_5" to="17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_6" to="307" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4_6" to="307" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":41_0" to="-42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":41_1" to="-53" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":41_1" to="-53" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":41_3" to="57" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":41_4" to="55" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":41_5" to="-42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_5" to="-42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":41_7" to="-53" fromLane="0" toLane="1" via=":41_16_0" dir="l" state="m"/>
    <connection from=":41_16" to="-53" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":41_8" to="57" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":41_9" to="55" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":41_9" to="55" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":41_11" to="-42" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":41_12" to="-53" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":41_13" to="57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_13" to="57" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":41_15" to="55" fromLane="0" toLane="1" via=":41_17_0" dir="l" state="m"/>
    <connection from=":41_17" to="55" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":45_0" to="94" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_1" to="64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_1" to="64" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":45_3" to="88" fromLane="0" toLane="1" via=":45_25_0" dir="L" state="m"/>
    <connection from=":45_25" to="88" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":45_4" to="60" fromLane="0" toLane="1" via=":45_26_0" dir="l" state="m"/>
    <connection from=":45_26" to="60" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":45_5" to="-46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_6" to="94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_7" to="64" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":45_7" to="64" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":45_9" to="88" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":45_10" to="60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_11" to="-46" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":45_12" to="94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_12" to="94" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":45_14" to="64" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":45_15" to="88" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_16" to="60" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":45_17" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_17" to="-46" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":45_19" to="94" fromLane="0" toLane="1" via=":45_27_0" dir="l" state="m"/>
    <connection from=":45_27" to="94" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":45_20" to="64" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_21" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_21" to="88" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":45_23" to="60" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":45_24" to="-46" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":47_0" to="-48" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":47_0" to="-48" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":47_2" to="-60" fromLane="0" toLane="1" via=":47_8_0" dir="l" state="m"/>
    <connection from=":47_8" to="-60" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":47_3" to="-109" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_4" to="-48" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":47_5" to="-60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_6" to="-109" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":47_6" to="-109" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":472_0" to="875" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_0" to="875" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":472_2" to="-473" fromLane="0" toLane="1" via=":472_8_0" dir="l" state="m"/>
    <connection from=":472_8" to="-473" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":472_3" to="-613" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":472_4" to="875" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":472_5" to="-473" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":472_6" to="-613" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":472_6" to="-613" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":488_0" to="615" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":488_0" to="615" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":488_2" to="613" fromLane="0" toLane="1" via=":488_8_0" dir="l" state="m"/>
    <connection from=":488_8" to="613" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":488_3" to="-489" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":488_4" to="615" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":488_5" to="613" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":488_6" to="-489" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":488_6" to="-489" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":49_0" to="-50" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_0" to="-50" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":49_2" to="-52" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":49_2" to="-52" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":492_0" to="623" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":492_0" to="623" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":492_2" to="-493" fromLane="0" toLane="1" via=":492_8_0" dir="l" state="m"/>
    <connection from=":492_8" to="-493" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":492_3" to="627" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":492_4" to="623" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":492_5" to="-493" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":492_6" to="627" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":492_6" to="627" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":507_0" to="639" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":507_0" to="639" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":507_2" to="-508" fromLane="0" toLane="1" via=":507_8_0" dir="l" state="m"/>
    <connection from=":507_8" to="-508" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":507_3" to="640" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":507_4" to="639" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":507_5" to="-508" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":507_6" to="640" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":507_6" to="640" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":509_0" to="642" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":509_1" to="-510" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":509_2" to="-639" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":509_3" to="642" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":509_3" to="642" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":509_5" to="-510" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":509_5" to="-510" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":509_7" to="-639" fromLane="0" toLane="1" via=":509_8_0" dir="l" state="m"/>
    <connection from=":509_8" to="-639" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":54_0" to="103" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_1" to="-55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_1" to="-55" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":54_3" to="97" fromLane="0" toLane="1" via=":54_16_0" dir="l" state="m"/>
    <connection from=":54_16" to="97" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":54_4" to="99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_5" to="103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_5" to="103" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":54_7" to="-55" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":54_8" to="97" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_9" to="99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_9" to="99" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":54_11" to="103" fromLane="0" toLane="1" via=":54_17_0" dir="l" state="m"/>
    <connection from=":54_17" to="103" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":54_12" to="-55" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_13" to="97" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_13" to="97" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":54_15" to="99" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":56_0" to="-97" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":56_0" to="-97" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":56_2" to="-57" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":56_3" to="305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_3" to="305" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":56_5" to="-97" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":56_6" to="-57" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":56_7" to="305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_7" to="305" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="-7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_1" to="20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_3" to="22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_4" to="36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_5" to="-7" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":6_5" to="-7" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":6_7" to="20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_8" to="22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_9" to="36" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":6_10" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_10" to="-7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_12" to="20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_12" to="20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_14" to="22" fromLane="0" toLane="1" via=":6_16_0" dir="L" state="m"/>
    <connection from=":6_16" to="22" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":6_15" to="36" fromLane="0" toLane="1" via=":6_17_0" dir="l" state="m"/>
    <connection from=":6_17" to="36" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":614_0" to="675" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":614_1" to="645" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":614_2" to="651" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":614_2" to="651" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":614_4" to="-615" fromLane="0" toLane="1" via=":614_25_0" dir="l" state="m"/>
    <connection from=":614_25" to="-615" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":614_5" to="679" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":614_6" to="675" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":614_7" to="645" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":614_7" to="645" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":614_9" to="651" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":614_10" to="-615" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":614_11" to="679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":614_11" to="679" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":614_13" to="675" fromLane="0" toLane="1" via=":614_26_0" dir="L" state="m"/>
    <connection from=":614_26" to="675" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":614_14" to="645" fromLane="0" toLane="1" via=":614_27_0" dir="l" state="m"/>
    <connection from=":614_27" to="645" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":614_15" to="651" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":614_16" to="-615" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":614_17" to="679" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":614_17" to="679" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":614_19" to="675" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":614_20" to="645" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":614_21" to="651" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":614_21" to="651" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":614_23" to="-615" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":614_24" to="679" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":622_0" to="681" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622_1" to="729" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":622_2" to="-623" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622_3" to="681" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_3" to="681" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":622_5" to="729" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622_5" to="729" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":622_7" to="-623" fromLane="0" toLane="1" via=":622_8_0" dir="l" state="m"/>
    <connection from=":622_8" to="-623" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":626_0" to="-627" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":626_0" to="-627" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":626_2" to="-856" fromLane="0" toLane="1" via=":626_8_0" dir="l" state="m"/>
    <connection from=":626_8" to="-856" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":626_3" to="-1007" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":626_4" to="-627" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":626_5" to="-856" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":626_6" to="-1007" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":626_6" to="-1007" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_0" to="309" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_1" to="319" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_1" to="319" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_3" to="107" fromLane="0" toLane="1" via=":63_16_0" dir="l" state="m"/>
    <connection from=":63_16" to="107" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":63_4" to="-64" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_5" to="309" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_5" to="309" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_7" to="319" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":63_8" to="107" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_9" to="-64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_9" to="-64" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_11" to="309" fromLane="0" toLane="1" via=":63_17_0" dir="l" state="m"/>
    <connection from=":63_17" to="309" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":63_12" to="319" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_13" to="107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_13" to="107" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_15" to="-64" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":641_0" to="866" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":641_1" to="856" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":641_2" to="-642" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":641_2" to="-642" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":641_4" to="874" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":641_5" to="855" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":641_6" to="866" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":641_7" to="856" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":641_7" to="856" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":641_9" to="-642" fromLane="0" toLane="1" via=":641_25_0" dir="l" state="m"/>
    <connection from=":641_25" to="-642" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":641_10" to="874" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":641_11" to="855" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":641_11" to="855" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":641_13" to="866" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":641_14" to="856" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":641_15" to="-642" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":641_16" to="874" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":641_16" to="874" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":641_18" to="855" fromLane="0" toLane="1" via=":641_26_0" dir="L" state="m"/>
    <connection from=":641_26" to="855" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":641_19" to="866" fromLane="0" toLane="1" via=":641_27_0" dir="l" state="m"/>
    <connection from=":641_27" to="866" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":641_20" to="856" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":641_21" to="-642" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":641_22" to="874" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":641_22" to="874" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":641_24" to="855" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":644_0" to="-645" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":644_0" to="-645" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":644_2" to="-1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":644_2" to="-1013" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":650_0" to="-651" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":650_0" to="-651" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":650_2" to="-875" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":650_2" to="-875" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":674_0" to="1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":674_0" to="1012" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":674_2" to="1067" fromLane="0" toLane="1" via=":674_16_0" dir="L" state="m"/>
    <connection from=":674_16" to="1067" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":674_3" to="1013" fromLane="0" toLane="1" via=":674_17_0" dir="l" state="m"/>
    <connection from=":674_17" to="1013" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":674_4" to="-675" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":674_5" to="1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":674_5" to="1012" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":674_7" to="1067" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":674_8" to="1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":674_9" to="-675" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":674_9" to="-675" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":674_11" to="1012" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":674_12" to="1067" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":674_13" to="1013" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":674_14" to="-675" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":674_14" to="-675" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":678_0" to="889" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":678_1" to="-679" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":678_1" to="-679" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":678_3" to="879" fromLane="0" toLane="1" via=":678_16_0" dir="l" state="m"/>
    <connection from=":678_16" to="879" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":678_4" to="881" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":678_5" to="889" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":678_5" to="889" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":678_7" to="-679" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":678_8" to="879" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":678_9" to="881" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":678_9" to="881" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":678_11" to="889" fromLane="0" toLane="1" via=":678_17_0" dir="l" state="m"/>
    <connection from=":678_17" to="889" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":678_12" to="-679" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":678_13" to="879" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":678_13" to="879" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":678_15" to="881" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":680_0" to="-879" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":680_0" to="-879" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":680_2" to="-681" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":680_2" to="-681" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":834_0" to="-846" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":834_1" to="-835" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":834_1" to="-835" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":834_3" to="994" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":834_3" to="994" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":834_5" to="-846" fromLane="0" toLane="1" via=":834_8_0" dir="l" state="m"/>
    <connection from=":834_8" to="-846" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":834_6" to="-835" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":834_7" to="994" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":865_0" to="1007" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":865_0" to="1007" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":865_2" to="-866" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":865_2" to="-866" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":87_0" to="-88" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":87_1" to="-107" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":87_1" to="-107" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":87_3" to="109" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":87_3" to="109" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":87_5" to="-88" fromLane="0" toLane="1" via=":87_8_0" dir="l" state="m"/>
    <connection from=":87_8" to="-88" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":87_6" to="-107" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":87_7" to="109" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":888_0" to="-1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":888_0" to="-1012" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":888_2" to="-889" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":888_2" to="-889" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":93_0" to="183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_0" to="183" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":93_2" to="111" fromLane="0" toLane="1" via=":93_16_0" dir="L" state="m"/>
    <connection from=":93_16" to="111" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":93_3" to="125" fromLane="0" toLane="1" via=":93_17_0" dir="l" state="m"/>
    <connection from=":93_17" to="125" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":93_4" to="-94" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":93_5" to="183" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":93_5" to="183" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":93_7" to="111" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":93_8" to="125" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":93_9" to="-94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_9" to="-94" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":93_11" to="183" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":93_12" to="111" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":93_13" to="125" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":93_14" to="-94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_14" to="-94" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":98_0" to="340" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_1" to="-99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_1" to="-99" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":98_3" to="334" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":98_4" to="328" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_5" to="340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_5" to="340" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":98_7" to="-99" fromLane="0" toLane="1" via=":98_16_0" dir="l" state="m"/>
    <connection from=":98_16" to="-99" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":98_8" to="334" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_9" to="328" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_9" to="328" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":98_11" to="340" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":98_12" to="-99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_13" to="334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_13" to="334" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":98_15" to="328" fromLane="0" toLane="1" via=":98_17_0" dir="l" state="m"/>
    <connection from=":98_17" to="328" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
