<?xml version="1.0" encoding="UTF-8"?>



<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="468.00,405.30" convBoundary="0.00,0.00,936.00,810.60" origBoundary="-468.00,-405.30,468.00,405.30" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="472.12,422.03 470.06,419.36 468.00,418.47 465.94,419.36 463.88,422.03"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="472.12,422.03 468.24,416.81 463.51,413.08 457.91,410.85 451.45,410.10"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="472.12,422.03 455.57,393.37"/>
        <lane id=":A1_2_1" index="1" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="474.89,420.43 458.34,391.77"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="474.89,420.43 471.61,412.87 470.52,405.30 471.61,397.73 474.89,390.17"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="8.34" length="21.71" width="3.20" shape="474.89,420.43 474.13,415.46 476.10,409.97 479.87,405.53 484.55,403.70"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="484.55,410.10 481.20,410.55 479.40,411.88 479.14,414.11 480.43,417.23"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="484.55,410.10 478.09,410.85 472.49,413.08 467.76,416.81 463.88,422.03"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="484.55,410.10 451.45,410.10"/>
        <lane id=":A1_8_1" index="1" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="484.55,406.90 451.45,406.90"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="484.55,406.90 476.36,405.95 469.26,403.12 463.25,398.39 458.34,391.77"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="8.34" length="21.71" width="3.20" shape="484.55,406.90 479.87,405.07 476.10,400.63 474.13,395.14 474.89,390.17"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="480.43,393.37 479.14,396.49 479.40,398.72 481.20,400.05 484.55,400.50"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="480.43,393.37 477.85,399.33 476.99,405.30 477.85,411.27 480.43,417.23"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="480.43,393.37 463.88,422.03"/>
        <lane id=":A1_14_1" index="1" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="477.66,391.77 461.11,420.43"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="477.66,391.77 472.75,398.39 466.74,403.12 459.64,405.95 451.45,406.90"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="8.34" length="21.71" width="3.20" shape="477.66,391.77 473.74,394.91 468.00,395.95 462.26,394.91 458.34,391.77"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="463.88,388.57 465.94,391.24 468.00,392.13 470.06,391.24 472.12,388.57"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="463.88,388.57 467.76,393.79 472.49,397.52 478.09,399.75 484.55,400.50"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="463.88,388.57 480.43,417.23"/>
        <lane id=":A1_20_1" index="1" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="461.11,390.17 477.66,418.83"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="461.11,390.17 464.39,397.73 465.48,405.30 464.39,412.87 461.11,420.43"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="8.34" length="21.71" width="3.20" shape="461.11,390.17 461.87,395.14 459.90,400.63 456.13,405.07 451.45,406.90"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="451.45,400.50 454.80,400.05 456.60,398.72 456.86,396.49 455.57,393.37"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="451.45,400.50 457.91,399.75 463.51,397.52 468.24,393.79 472.12,388.57"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="451.45,400.50 484.55,400.50"/>
        <lane id=":A1_26_1" index="1" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="451.45,403.70 484.55,403.70"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="451.45,403.70 459.64,404.65 466.74,407.48 472.75,412.21 477.66,418.83"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" disallow="pedestrian" speed="8.34" length="21.71" width="3.20" shape="451.45,403.70 456.13,405.53 459.90,409.97 461.87,415.46 461.11,420.43"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="455.57,417.23 456.86,414.11 456.60,411.88 454.80,410.55 451.45,410.10"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="455.57,417.23 458.15,411.27 459.01,405.30 458.15,399.33 455.57,393.37"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="455.57,417.23 472.12,388.57"/>
        <lane id=":A1_32_1" index="1" disallow="pedestrian" speed="13.00" length="33.10" width="3.20" shape="458.34,418.83 474.89,390.17"/>
    </edge>
    <edge id=":A1_34" function="internal">
        <lane id=":A1_34_0" index="0" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="458.34,418.83 463.25,412.21 469.26,407.48 476.36,404.65 484.55,403.70"/>
    </edge>
    <edge id=":A1_35" function="internal">
        <lane id=":A1_35_0" index="0" disallow="pedestrian" speed="8.34" length="21.71" width="3.20" shape="458.34,418.83 462.26,415.69 468.00,414.65 473.74,415.69 477.66,418.83"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1B2 B2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="480.82,414.70 469.73,421.10"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="482.55,398.90 482.55,411.70"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1B6 B6A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="469.73,389.50 480.82,395.90"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1B5 B5A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="455.18,395.90 466.27,389.50"/>
    </edge>
    <edge id=":A1_c4" function="crossing" crossingEdges="A1B4 B4A1">
        <lane id=":A1_c4_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="453.45,411.70 453.45,398.90"/>
    </edge>
    <edge id=":A1_c5" function="crossing" crossingEdges="A1B3 B3A1">
        <lane id=":A1_c5_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="466.27,421.10 455.18,414.70"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="465.27,422.83 467.00,423.83 469.00,423.83 470.73,422.83 469.82,421.52 468.91,420.73 468.00,420.47 467.09,420.73 466.18,421.52"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="481.82,416.43 483.55,415.43 484.55,413.70 484.55,411.70 482.96,411.83 481.82,412.23 481.13,412.88 480.91,413.80 481.13,414.99"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="484.55,398.90 484.55,396.90 483.55,395.17 481.82,394.17 481.13,395.61 480.91,396.80 481.13,397.72 481.82,398.37 482.96,398.77"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="470.73,387.77 469.00,386.77 467.00,386.77 465.27,387.77 466.18,389.08 467.09,389.87 468.00,390.13 468.91,389.87 469.82,389.08"/>
    </edge>
    <edge id=":A1_w4" function="walkingarea">
        <lane id=":A1_w4_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="454.18,394.17 452.45,395.17 451.45,396.90 451.45,398.90 453.04,398.77 454.18,398.37 454.87,397.72 455.09,396.80 454.87,395.61"/>
    </edge>
    <edge id=":A1_w5" function="walkingarea">
        <lane id=":A1_w5_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="451.45,411.70 451.45,413.70 452.45,415.43 454.18,416.43 454.87,414.99 455.09,413.80 454.87,412.88 454.18,412.23 453.04,411.83"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="591.85,410.10 589.63,410.85 587.07,413.08 584.15,416.81 583.01,418.64"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="591.85,410.10 568.45,410.10"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="591.85,406.90 568.45,406.90"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="591.85,406.90 588.83,406.18"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="583.01,418.64 580.88,422.03"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="588.83,406.18 587.90,405.95 583.84,403.12 579.65,398.39 575.34,391.77"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="580.88,388.57 584.15,393.79 587.07,397.52 589.63,399.75 591.85,400.50"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="580.88,388.57 584.50,396.93 585.71,405.30 584.50,413.67 580.88,422.03"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="578.11,390.17 581.39,397.73 582.48,405.30 581.39,412.87 578.11,420.43"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="578.11,390.17 581.13,397.49 580.53,402.72 576.30,405.85 568.45,406.90"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="568.45,400.50 571.80,400.05 573.60,398.72 573.76,397.30"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="568.45,400.50 591.85,400.50"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="568.45,403.70 591.85,403.70"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="568.45,403.70 573.76,404.41"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="573.76,397.30 573.86,396.49 572.57,393.37"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="573.76,404.41 576.30,404.75 580.53,407.88 581.13,413.11 578.11,420.43"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="572.57,417.23 573.86,414.11 573.60,411.88 571.80,410.55 568.45,410.10"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="572.57,417.23 575.15,411.27 576.01,405.30 575.15,399.33 572.57,393.37"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="575.34,418.83 578.27,412.07 579.25,405.30 578.27,398.53 575.34,391.77"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="575.34,418.83 579.65,412.21 583.84,407.48 587.90,404.65 591.85,403.70"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="589.85,398.90 589.85,411.70"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B6 B6B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="572.18,395.90 583.27,389.50"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="570.45,411.70 570.45,398.90"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="583.27,421.10 572.18,414.70"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="582.27,422.83 584.00,423.83 591.85,413.70 591.85,411.70 590.71,412.01 589.38,412.94 587.88,414.48 586.19,416.65 584.32,419.43"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="591.85,398.90 591.85,396.90 584.00,386.77 582.27,387.77 584.32,391.17 586.19,393.95 587.88,396.12 589.38,397.66 590.71,398.59"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="571.18,394.17 569.45,395.17 568.45,396.90 568.45,398.90 570.04,398.77 571.18,398.37 571.87,397.72 572.09,396.80 571.87,395.61"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="568.45,411.70 568.45,413.70 569.45,415.43 571.18,416.43 571.87,414.99 572.09,413.80 571.87,412.88 571.18,412.23 570.04,411.83"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="525.77,514.96 524.01,513.41 520.79,512.31 516.11,511.65 513.95,511.57"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="525.77,514.96 514.07,494.69"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="528.54,513.36 516.84,493.09"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="528.54,513.36 527.65,510.38"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="513.95,511.57 509.95,511.42"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="527.65,510.38 527.38,509.47 527.81,504.52 529.81,498.53 533.39,491.49"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="538.93,494.69 536.05,500.13 534.27,504.52 533.62,507.87 534.08,510.16"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="538.93,494.69 533.50,502.01 526.86,507.24 519.01,510.38 509.95,511.42"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="536.16,493.09 531.25,499.71 525.24,504.44 518.14,507.28 509.95,508.22"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="536.16,493.09 531.33,499.37 526.50,501.46 521.67,499.37 516.84,493.09"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="522.38,489.89 524.44,492.57 526.50,493.46 527.81,492.89"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="522.38,489.89 534.08,510.16"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="519.61,491.49 531.31,511.76"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="519.61,491.49 521.65,496.45"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="527.81,492.89 528.56,492.57 530.62,489.89"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="521.65,496.45 522.63,498.81 522.03,504.04 517.80,507.18 509.95,508.22"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="509.95,501.82 513.30,501.38 515.10,500.04 515.36,497.81 514.07,494.69"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="509.95,501.82 516.41,501.08 522.01,498.84 526.74,495.11 530.62,489.89"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="509.95,505.02 517.28,504.18 523.62,501.64 528.99,497.41 533.39,491.49"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="509.95,505.02 517.84,505.45 524.03,506.71 528.52,508.81 531.31,511.76"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="534.47,507.62 523.38,514.02"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="528.23,490.82 539.32,497.22"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A1 A1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="513.68,497.22 524.77,490.82"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="511.95,513.02 511.95,500.22"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="509.95,513.02 509.95,515.02 522.65,516.76 524.38,515.76 523.54,514.92 522.08,514.24 519.99,513.71 517.27,513.33 513.92,513.10"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="535.47,509.36 537.20,508.36 542.05,496.49 540.32,495.49 538.40,498.97 536.92,501.98 535.89,504.52 535.31,506.60 535.16,508.21"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="529.23,489.09 527.50,488.09 525.50,488.09 523.77,489.09 524.68,490.41 525.59,491.20 526.50,491.46 527.41,491.20 528.32,490.41"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="512.68,495.49 510.95,496.49 509.95,498.22 509.95,500.22 511.54,500.09 512.68,499.70 513.37,499.04 513.59,498.12 513.37,496.94"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="426.05,511.42 419.89,511.65 415.21,512.31 411.99,513.41 410.23,514.96"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="426.05,511.42 416.99,510.38 409.14,507.24 402.50,502.01 397.07,494.69"/>
        <lane id=":B3_1_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="426.05,508.22 417.86,507.28 410.76,504.44 404.75,499.71 399.84,493.09"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="426.05,508.22 418.20,507.18 413.97,504.04 413.37,498.81 416.39,491.49"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="421.93,494.69 420.64,497.81 420.90,500.04 422.05,500.89"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="421.93,494.69 410.23,514.96"/>
        <lane id=":B3_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="419.16,493.09 407.46,513.36"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="419.16,493.09 415.89,497.34"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="422.05,500.89 422.70,501.38 426.05,501.82"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="415.89,497.34 414.33,499.37 409.50,501.46 404.67,499.37 399.84,493.09"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="405.38,489.89 407.44,492.57 409.50,493.46 411.56,492.57 413.62,489.89"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="405.38,489.89 409.26,495.11 413.99,498.84 419.59,501.08 426.05,501.82"/>
        <lane id=":B3_9_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="402.61,491.49 407.01,497.41 412.38,501.64 418.72,504.18 426.05,505.02"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="402.61,491.49 406.19,498.53 408.19,504.52 408.62,509.47 407.46,513.36"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="401.92,510.16 402.38,507.87 401.73,504.52 399.95,500.13 398.94,498.23"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="401.92,510.16 413.62,489.89"/>
        <lane id=":B3_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="404.69,511.76 416.39,491.49"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="404.69,511.76 406.83,509.50"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="398.94,498.23 397.07,494.69"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="406.83,509.50 407.48,508.81 411.97,506.71 418.16,505.45 426.05,505.02"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="424.05,500.22 424.05,513.02"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3A1 A1B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="411.23,490.82 422.32,497.22"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="396.68,497.22 407.77,490.82"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="412.62,514.02 401.53,507.62"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="411.62,515.76 413.35,516.76 426.05,515.02 426.05,513.02 422.08,513.10 418.73,513.33 416.01,513.71 413.92,514.24 412.46,514.92"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="426.05,500.22 426.05,498.22 425.05,496.49 423.32,495.49 422.63,496.94 422.41,498.12 422.63,499.04 423.32,499.70 424.46,500.09"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="412.23,489.09 410.50,488.09 408.50,488.09 406.77,489.09 407.68,490.41 408.59,491.20 409.50,491.46 410.41,491.20 411.32,490.41"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="395.68,495.49 393.95,496.49 398.80,508.36 400.53,509.36 400.84,508.21 400.69,506.60 400.11,504.52 399.08,501.98 397.60,498.97"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="355.12,422.03 351.85,416.81 348.93,413.08 346.37,410.85 344.15,410.10"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="355.12,422.03 351.50,413.67 350.29,405.30 351.50,396.93 355.12,388.57"/>
        <lane id=":B4_1_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="357.89,420.43 354.61,412.87 353.52,405.30 354.61,397.73 357.89,390.17"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="357.89,420.43 354.87,413.11 355.47,407.88 359.70,404.75 367.55,403.70"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="367.55,410.10 364.20,410.55 362.40,411.88 362.24,413.30"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="367.55,410.10 344.15,410.10"/>
        <lane id=":B4_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="367.55,406.90 344.15,406.90"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="367.55,406.90 362.24,406.19"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="362.24,413.30 362.14,414.11 363.43,417.23"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="362.24,406.19 359.70,405.85 355.47,402.72 354.87,397.49 357.89,390.17"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="363.43,393.37 362.14,396.49 362.40,398.72 364.20,400.05 367.55,400.50"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="363.43,393.37 360.85,399.33 359.99,405.30 360.85,411.27 363.43,417.23"/>
        <lane id=":B4_9_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="360.66,391.77 357.73,398.53 356.75,405.30 357.73,412.07 360.66,418.83"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="360.66,391.77 356.35,398.39 352.16,403.12 348.10,405.95 344.15,406.90"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="344.15,400.50 346.37,399.75 348.93,397.52 351.85,393.79 352.99,391.96"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="344.15,400.50 367.55,400.50"/>
        <lane id=":B4_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="344.15,403.70 367.55,403.70"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="344.15,403.70 347.17,404.42"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="352.99,391.96 355.12,388.57"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="347.17,404.42 348.10,404.65 352.16,407.48 356.35,412.21 360.66,418.83"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="363.82,414.70 352.73,421.10"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4A1 A1B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="365.55,398.90 365.55,411.70"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4B5 B5B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="352.73,389.50 363.82,395.90"/>
    </edge>
    <edge id=":B4_c3" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="346.15,411.70 346.15,398.90"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="344.15,411.70 344.15,413.70 352.00,423.83 353.73,422.83 351.68,419.43 349.81,416.65 348.12,414.48 346.62,412.94 345.29,412.01"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="364.82,416.43 366.55,415.43 367.55,413.70 367.55,411.70 365.96,411.83 364.82,412.23 364.13,412.88 363.91,413.80 364.13,414.99"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="367.55,398.90 367.55,396.90 366.55,395.17 364.82,394.17 364.13,395.61 363.91,396.80 364.13,397.72 364.82,398.37 365.96,398.77"/>
    </edge>
    <edge id=":B4_w3" function="walkingarea">
        <lane id=":B4_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="353.73,387.77 352.00,386.77 344.15,396.90 344.15,398.90 345.29,398.59 346.62,397.66 348.12,396.12 349.81,393.95 351.68,391.17"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="413.62,320.71 411.56,318.03 409.50,317.14 408.19,317.71"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="413.62,320.71 401.92,300.44"/>
        <lane id=":B5_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="416.39,319.11 404.69,298.84"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="416.39,319.11 414.35,314.15"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="408.19,317.71 407.44,318.03 405.38,320.71"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="414.35,314.15 413.37,311.79 413.97,306.56 418.20,303.42 426.05,302.37"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="426.05,308.77 422.70,309.22 420.90,310.56 420.64,312.79 421.93,315.91"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="426.05,308.77 419.59,309.52 413.99,311.76 409.26,315.49 405.38,320.71"/>
        <lane id=":B5_5_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="426.05,305.57 418.72,306.42 412.38,308.96 407.01,313.19 402.61,319.11"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="426.05,305.57 418.16,305.15 411.97,303.89 407.48,301.79 404.69,298.84"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="410.23,295.64 411.99,297.19 415.21,298.29 419.89,298.95 422.05,299.03"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="410.23,295.64 421.93,315.91"/>
        <lane id=":B5_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="407.46,297.24 419.16,317.51"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="407.46,297.24 408.35,300.22"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="422.05,299.03 426.05,299.17"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="408.35,300.22 408.62,301.13 408.19,306.07 406.19,312.07 402.61,319.11"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="397.07,315.91 399.95,310.47 401.73,306.07 402.38,302.73 401.92,300.44"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="397.07,315.91 402.50,308.59 409.14,303.36 416.99,300.22 426.05,299.17"/>
        <lane id=":B5_13_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="399.84,317.51 404.75,310.89 410.76,306.16 417.86,303.32 426.05,302.37"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="399.84,317.51 404.67,311.23 409.50,309.14 414.33,311.23 419.16,317.51"/>
    </edge>
    <edge id=":B5_c0" function="crossing" crossingEdges="B5A1 A1B5">
        <lane id=":B5_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="422.32,313.37 411.23,319.77"/>
    </edge>
    <edge id=":B5_c1" function="crossing" crossingEdges="B5B6 B6B5">
        <lane id=":B5_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="424.05,297.57 424.05,310.37"/>
    </edge>
    <edge id=":B5_c2" function="crossing" crossingEdges="B5C5 C5B5">
        <lane id=":B5_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="401.53,302.97 412.62,296.57"/>
    </edge>
    <edge id=":B5_c3" function="crossing" crossingEdges="B5B4 B4B5">
        <lane id=":B5_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="407.77,319.77 396.68,313.37"/>
    </edge>
    <edge id=":B5_w0" function="walkingarea">
        <lane id=":B5_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="406.77,321.51 408.50,322.51 410.50,322.51 412.23,321.51 411.32,320.19 410.41,319.40 409.50,319.14 408.59,319.40 407.68,320.19"/>
    </edge>
    <edge id=":B5_w1" function="walkingarea">
        <lane id=":B5_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="423.32,315.11 425.05,314.11 426.05,312.37 426.05,310.37 424.46,310.51 423.32,310.90 422.63,311.56 422.41,312.48 422.63,313.66"/>
    </edge>
    <edge id=":B5_w2" function="walkingarea">
        <lane id=":B5_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="426.05,297.57 426.05,295.57 413.35,293.84 411.62,294.84 412.46,295.68 413.92,296.36 416.01,296.89 418.73,297.27 422.08,297.50"/>
    </edge>
    <edge id=":B5_w3" function="walkingarea">
        <lane id=":B5_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="400.53,301.24 398.80,302.24 393.95,314.11 395.68,315.11 397.60,311.63 399.08,308.62 400.11,306.07 400.69,304.00 400.84,302.39"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="530.62,320.71 528.56,318.03 526.50,317.14 524.44,318.03 522.38,320.71"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="530.62,320.71 526.74,315.49 522.01,311.76 516.41,309.52 509.95,308.77"/>
        <lane id=":B6_1_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="533.39,319.11 528.99,313.19 523.62,308.96 517.28,306.42 509.95,305.57"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="533.39,319.11 529.81,312.07 527.81,306.07 527.38,301.13 528.54,297.24"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="534.08,300.44 533.62,302.73 534.27,306.07 536.05,310.47 537.06,312.37"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="534.08,300.44 522.38,320.71"/>
        <lane id=":B6_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="531.31,298.84 519.61,319.11"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="531.31,298.84 529.17,301.10"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="537.06,312.37 538.93,315.91"/>
    </edge>
    <edge id=":B6_17" function="internal">
        <lane id=":B6_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="529.17,301.10 528.52,301.79 524.03,303.89 517.84,305.15 509.95,305.57"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="509.95,299.17 516.11,298.95 520.79,298.29 524.01,297.19 525.77,295.64"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="509.95,299.17 519.01,300.22 526.86,303.36 533.50,308.59 538.93,315.91"/>
        <lane id=":B6_9_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="509.95,302.37 518.14,303.32 525.24,306.16 531.25,310.89 536.16,317.51"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="509.95,302.37 517.80,303.42 522.03,306.56 522.63,311.79 519.61,319.11"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="514.07,315.91 515.36,312.79 515.10,310.56 513.95,309.71"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="514.07,315.91 525.77,295.64"/>
        <lane id=":B6_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="516.84,317.51 528.54,297.24"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="516.84,317.51 520.11,313.26"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="513.95,309.71 513.30,309.22 509.95,308.77"/>
    </edge>
    <edge id=":B6_19" function="internal">
        <lane id=":B6_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="520.11,313.26 521.67,311.23 526.50,309.14 531.33,311.23 536.16,317.51"/>
    </edge>
    <edge id=":B6_c0" function="crossing" crossingEdges="B6B1 B1B6">
        <lane id=":B6_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="539.32,313.37 528.23,319.77"/>
    </edge>
    <edge id=":B6_c1" function="crossing" crossingEdges="B6C6 C6B6">
        <lane id=":B6_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="523.38,296.57 534.47,302.97"/>
    </edge>
    <edge id=":B6_c2" function="crossing" crossingEdges="B6B5 B5B6">
        <lane id=":B6_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="511.95,310.37 511.95,297.57"/>
    </edge>
    <edge id=":B6_c3" function="crossing" crossingEdges="B6A1 A1B6">
        <lane id=":B6_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="524.77,319.77 513.68,313.37"/>
    </edge>
    <edge id=":B6_w0" function="walkingarea">
        <lane id=":B6_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="523.77,321.51 525.50,322.51 527.50,322.51 529.23,321.51 528.32,320.19 527.41,319.40 526.50,319.14 525.59,319.40 524.68,320.19"/>
    </edge>
    <edge id=":B6_w1" function="walkingarea">
        <lane id=":B6_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="540.32,315.11 542.05,314.11 537.20,302.24 535.47,301.24 535.16,302.39 535.31,304.00 535.89,306.07 536.92,308.62 538.40,311.63"/>
    </edge>
    <edge id=":B6_w2" function="walkingarea">
        <lane id=":B6_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="524.38,294.84 522.65,293.84 509.95,295.57 509.95,297.57 513.92,297.50 517.27,297.27 519.99,296.89 522.08,296.36 523.54,295.68"/>
    </edge>
    <edge id=":B6_w3" function="walkingarea">
        <lane id=":B6_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="509.95,310.37 509.95,312.37 510.95,314.11 512.68,315.11 513.37,313.66 513.59,312.48 513.37,311.56 512.68,310.90 511.54,310.51"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="708.85,410.10 706.63,410.85 704.07,413.08 701.15,416.81 700.01,418.64"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="708.85,410.10 685.45,410.10"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="708.85,406.90 685.45,406.90"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="708.85,406.90 705.83,406.18"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="700.01,418.64 697.88,422.03"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="705.83,406.18 704.90,405.95 700.84,403.12 696.65,398.39 692.34,391.77"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="697.88,388.57 701.15,393.79 704.07,397.52 706.63,399.75 708.85,400.50"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="697.88,388.57 701.50,396.93 702.71,405.30 701.50,413.67 697.88,422.03"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="695.11,390.17 698.39,397.73 699.48,405.30 698.39,412.87 695.11,420.43"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="695.11,390.17 698.13,397.49 697.53,402.72 693.30,405.85 685.45,406.90"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="685.45,400.50 688.80,400.05 690.60,398.72 690.76,397.30"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="685.45,400.50 708.85,400.50"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="685.45,403.70 708.85,403.70"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="685.45,403.70 690.76,404.41"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="690.76,397.30 690.86,396.49 689.57,393.37"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="690.76,404.41 693.30,404.75 697.53,407.88 698.13,413.11 695.11,420.43"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="689.57,417.23 690.86,414.11 690.60,411.88 688.80,410.55 685.45,410.10"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="689.57,417.23 692.15,411.27 693.01,405.30 692.15,399.33 689.57,393.37"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="692.34,418.83 695.27,412.07 696.25,405.30 695.27,398.53 692.34,391.77"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="692.34,418.83 696.65,412.21 700.84,407.48 704.90,404.65 708.85,403.70"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="706.85,398.90 706.85,411.70"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C6 C6C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="689.18,395.90 700.27,389.50"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="687.45,411.70 687.45,398.90"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="700.27,421.10 689.18,414.70"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="699.27,422.83 701.00,423.83 708.85,413.70 708.85,411.70 707.71,412.01 706.38,412.94 704.88,414.48 703.19,416.65 701.32,419.43"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="708.85,398.90 708.85,396.90 701.00,386.77 699.27,387.77 701.32,391.17 703.19,393.95 704.88,396.12 706.38,397.66 707.71,398.59"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="688.18,394.17 686.45,395.17 685.45,396.90 685.45,398.90 687.04,398.77 688.18,398.37 688.87,397.72 689.09,396.80 688.87,395.61"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="685.45,411.70 685.45,413.70 686.45,415.43 688.18,416.43 688.87,414.99 689.09,413.80 688.87,412.88 688.18,412.23 687.04,411.83"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="584.27,616.28 582.51,614.74 579.29,613.63 574.61,612.97 572.45,612.89"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="584.27,616.28 572.57,596.02"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="587.04,614.68 575.34,594.42"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="587.04,614.68 586.15,611.70"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="572.45,612.89 568.45,612.75"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="586.15,611.70 585.88,610.79 586.31,605.85 588.31,599.86 591.89,592.82"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="597.43,596.02 594.55,601.46 592.77,605.85 592.12,609.19 592.58,611.48"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="597.43,596.02 592.00,603.34 585.36,608.57 577.51,611.70 568.45,612.75"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="594.66,594.42 589.75,601.04 583.74,605.77 576.64,608.60 568.45,609.55"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="594.66,594.42 589.83,600.69 585.00,602.78 580.17,600.69 575.34,594.42"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="580.88,591.22 582.94,593.89 585.00,594.78 586.31,594.22"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="580.88,591.22 592.58,611.48"/>
        <lane id=":C2_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="578.11,592.82 589.81,613.08"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="578.11,592.82 580.15,597.77"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="586.31,594.22 587.06,593.89 589.12,591.22"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="580.15,597.77 581.13,600.14 580.53,605.37 576.30,608.50 568.45,609.55"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="568.45,603.15 571.80,602.70 573.60,601.37 573.86,599.14 572.57,596.02"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="568.45,603.15 574.91,602.40 580.51,600.17 585.24,596.44 589.12,591.22"/>
        <lane id=":C2_13_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="568.45,606.35 575.78,605.50 582.12,602.97 587.49,598.74 591.89,592.82"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="568.45,606.35 576.34,606.77 582.53,608.03 587.02,610.14 589.81,613.08"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="592.97,608.95 581.88,615.35"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="586.73,592.15 597.82,598.55"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="572.18,598.55 583.27,592.15"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="570.45,614.35 570.45,601.55"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="568.45,614.35 568.45,616.35 581.15,618.08 582.88,617.08 582.04,616.25 580.58,615.56 578.49,615.03 575.77,614.65 572.42,614.43"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="593.97,610.68 595.70,609.68 600.55,597.82 598.82,596.82 596.90,600.30 595.42,603.31 594.39,605.85 593.81,607.93 593.66,609.54"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="587.73,590.42 586.00,589.42 584.00,589.42 582.27,590.42 583.18,591.73 584.09,592.52 585.00,592.78 585.91,592.52 586.82,591.73"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="571.18,596.82 569.45,597.82 568.45,599.55 568.45,601.55 570.04,601.42 571.18,601.02 571.87,600.37 572.09,599.45 571.87,598.26"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="367.55,612.75 361.39,612.97 356.71,613.63 353.49,614.74 351.73,616.28"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="367.55,612.75 358.49,611.70 350.64,608.57 344.00,603.34 338.57,596.02"/>
        <lane id=":C3_1_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="367.55,609.55 359.36,608.60 352.26,605.77 346.25,601.04 341.34,594.42"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="367.55,609.55 359.70,608.50 355.47,605.37 354.87,600.14 357.89,592.82"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="363.43,596.02 362.14,599.14 362.40,601.37 363.55,602.22"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="363.43,596.02 351.73,616.28"/>
        <lane id=":C3_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="360.66,594.42 348.96,614.68"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="360.66,594.42 357.39,598.67"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="363.55,602.22 364.20,602.70 367.55,603.15"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="357.39,598.67 355.83,600.69 351.00,602.78 346.17,600.69 341.34,594.42"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="346.88,591.22 348.94,593.89 351.00,594.78 353.06,593.89 355.12,591.22"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="346.88,591.22 350.76,596.44 355.49,600.17 361.09,602.40 367.55,603.15"/>
        <lane id=":C3_9_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="344.11,592.82 348.51,598.74 353.88,602.97 360.22,605.50 367.55,606.35"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="344.11,592.82 347.69,599.86 349.69,605.85 350.12,610.79 348.96,614.68"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="343.42,611.48 343.88,609.19 343.23,605.85 341.45,601.46 340.44,599.55"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="343.42,611.48 355.12,591.22"/>
        <lane id=":C3_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="346.19,613.08 357.89,592.82"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="346.19,613.08 348.33,610.82"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="340.44,599.55 338.57,596.02"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="348.33,610.82 348.98,610.14 353.47,608.03 359.66,606.77 367.55,606.35"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="365.55,601.55 365.55,614.35"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="352.73,592.15 363.82,598.55"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="338.18,598.55 349.27,592.15"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="354.12,615.35 343.03,608.95"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="353.12,617.08 354.85,618.08 367.55,616.35 367.55,614.35 363.58,614.43 360.23,614.65 357.51,615.03 355.42,615.56 353.96,616.25"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="367.55,601.55 367.55,599.55 366.55,597.82 364.82,596.82 364.13,598.26 363.91,599.45 364.13,600.37 364.82,601.02 365.96,601.42"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="353.73,590.42 352.00,589.42 350.00,589.42 348.27,590.42 349.18,591.73 350.09,592.52 351.00,592.78 351.91,592.52 352.82,591.73"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="337.18,596.82 335.45,597.82 340.30,609.68 342.03,610.68 342.34,609.54 342.19,607.93 341.61,605.85 340.58,603.31 339.10,600.30"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="238.12,422.03 234.85,416.81 231.93,413.08 229.37,410.85 227.15,410.10"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="238.12,422.03 234.50,413.67 233.29,405.30 234.50,396.93 238.12,388.57"/>
        <lane id=":C4_1_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="240.89,420.43 237.61,412.87 236.52,405.30 237.61,397.73 240.89,390.17"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="240.89,420.43 237.87,413.11 238.47,407.88 242.70,404.75 250.55,403.70"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="250.55,410.10 247.20,410.55 245.40,411.88 245.24,413.30"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="250.55,410.10 227.15,410.10"/>
        <lane id=":C4_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="250.55,406.90 227.15,406.90"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="250.55,406.90 245.24,406.19"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="245.24,413.30 245.14,414.11 246.43,417.23"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="245.24,406.19 242.70,405.85 238.47,402.72 237.87,397.49 240.89,390.17"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="246.43,393.37 245.14,396.49 245.40,398.72 247.20,400.05 250.55,400.50"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="246.43,393.37 243.85,399.33 242.99,405.30 243.85,411.27 246.43,417.23"/>
        <lane id=":C4_9_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="243.66,391.77 240.73,398.53 239.75,405.30 240.73,412.07 243.66,418.83"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="243.66,391.77 239.35,398.39 235.16,403.12 231.10,405.95 227.15,406.90"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="227.15,400.50 229.37,399.75 231.93,397.52 234.85,393.79 235.99,391.96"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="227.15,400.50 250.55,400.50"/>
        <lane id=":C4_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="227.15,403.70 250.55,403.70"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="227.15,403.70 230.17,404.42"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="235.99,391.96 238.12,388.57"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="230.17,404.42 231.10,404.65 235.16,407.48 239.35,412.21 243.66,418.83"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="246.82,414.70 235.73,421.10"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="248.55,398.90 248.55,411.70"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4C5 C5C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="235.73,389.50 246.82,395.90"/>
    </edge>
    <edge id=":C4_c3" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="229.15,411.70 229.15,398.90"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="227.15,411.70 227.15,413.70 235.00,423.83 236.73,422.83 234.68,419.43 232.81,416.65 231.12,414.48 229.62,412.94 228.29,412.01"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="247.82,416.43 249.55,415.43 250.55,413.70 250.55,411.70 248.96,411.83 247.82,412.23 247.13,412.88 246.91,413.80 247.13,414.99"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="250.55,398.90 250.55,396.90 249.55,395.17 247.82,394.17 247.13,395.61 246.91,396.80 247.13,397.72 247.82,398.37 248.96,398.77"/>
    </edge>
    <edge id=":C4_w3" function="walkingarea">
        <lane id=":C4_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="236.73,387.77 235.00,386.77 227.15,396.90 227.15,398.90 228.29,398.59 229.62,397.66 231.12,396.12 232.81,393.95 234.68,391.17"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="355.12,219.38 353.06,216.71 351.00,215.82 349.69,216.38"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="355.12,219.38 343.42,199.12"/>
        <lane id=":C5_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="357.89,217.78 346.19,197.52"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="357.89,217.78 355.85,212.83"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="349.69,216.38 348.94,216.71 346.88,219.38"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="355.85,212.83 354.87,210.46 355.47,205.23 359.70,202.10 367.55,201.05"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="367.55,207.45 364.20,207.90 362.40,209.23 362.14,211.46 363.43,214.58"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="367.55,207.45 361.09,208.20 355.49,210.43 350.76,214.16 346.88,219.38"/>
        <lane id=":C5_5_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="367.55,204.25 360.22,205.10 353.88,207.63 348.51,211.86 344.11,217.78"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="367.55,204.25 359.66,203.83 353.47,202.57 348.98,200.46 346.19,197.52"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="351.73,194.32 353.49,195.86 356.71,196.97 361.39,197.63 363.55,197.71"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="351.73,194.32 363.43,214.58"/>
        <lane id=":C5_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="348.96,195.92 360.66,216.18"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="348.96,195.92 349.85,198.90"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="363.55,197.71 367.55,197.85"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="349.85,198.90 350.12,199.81 349.69,204.75 347.69,210.74 344.11,217.78"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="338.57,214.58 341.45,209.14 343.23,204.75 343.88,201.41 343.42,199.12"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="338.57,214.58 344.00,207.26 350.64,202.03 358.49,198.90 367.55,197.85"/>
        <lane id=":C5_13_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="341.34,216.18 346.25,209.56 352.26,204.83 359.36,202.00 367.55,201.05"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="341.34,216.18 346.17,209.91 351.00,207.82 355.83,209.91 360.66,216.18"/>
    </edge>
    <edge id=":C5_c0" function="crossing" crossingEdges="C5B5 B5C5">
        <lane id=":C5_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="363.82,212.05 352.73,218.45"/>
    </edge>
    <edge id=":C5_c1" function="crossing" crossingEdges="C5C6 C6C5">
        <lane id=":C5_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="365.55,196.25 365.55,209.05"/>
    </edge>
    <edge id=":C5_c2" function="crossing" crossingEdges="C5D5 D5C5">
        <lane id=":C5_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="343.03,201.65 354.12,195.25"/>
    </edge>
    <edge id=":C5_c3" function="crossing" crossingEdges="C5C4 C4C5">
        <lane id=":C5_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="349.27,218.45 338.18,212.05"/>
    </edge>
    <edge id=":C5_w0" function="walkingarea">
        <lane id=":C5_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="348.27,220.18 350.00,221.18 352.00,221.18 353.73,220.18 352.82,218.87 351.91,218.08 351.00,217.82 350.09,218.08 349.18,218.87"/>
    </edge>
    <edge id=":C5_w1" function="walkingarea">
        <lane id=":C5_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="364.82,213.78 366.55,212.78 367.55,211.05 367.55,209.05 365.96,209.18 364.82,209.58 364.13,210.23 363.91,211.15 364.13,212.34"/>
    </edge>
    <edge id=":C5_w2" function="walkingarea">
        <lane id=":C5_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="367.55,196.25 367.55,194.25 354.85,192.52 353.12,193.52 353.96,194.35 355.42,195.04 357.51,195.57 360.23,195.95 363.58,196.17"/>
    </edge>
    <edge id=":C5_w3" function="walkingarea">
        <lane id=":C5_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="342.03,199.92 340.30,200.92 335.45,212.78 337.18,213.78 339.10,210.30 340.58,207.29 341.61,204.75 342.19,202.67 342.34,201.06"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="589.12,219.38 587.06,216.71 585.00,215.82 582.94,216.71 580.88,219.38"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="589.12,219.38 585.24,214.16 580.51,210.43 574.91,208.20 568.45,207.45"/>
        <lane id=":C6_1_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="591.89,217.78 587.49,211.86 582.12,207.63 575.78,205.10 568.45,204.25"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="591.89,217.78 588.31,210.74 586.31,204.75 585.88,199.81 587.04,195.92"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="592.58,199.12 592.12,201.41 592.77,204.75 594.55,209.14 595.56,211.05"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="592.58,199.12 580.88,219.38"/>
        <lane id=":C6_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="589.81,197.52 578.11,217.78"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="589.81,197.52 587.67,199.77"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="595.56,211.05 597.43,214.58"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="587.67,199.77 587.02,200.46 582.53,202.57 576.34,203.83 568.45,204.25"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="568.45,197.85 574.61,197.63 579.29,196.97 582.51,195.86 584.27,194.32"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="568.45,197.85 577.51,198.90 585.36,202.03 592.00,207.26 597.43,214.58"/>
        <lane id=":C6_9_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="568.45,201.05 576.64,202.00 583.74,204.83 589.75,209.56 594.66,216.18"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="568.45,201.05 576.30,202.10 580.53,205.23 581.13,210.46 578.11,217.78"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="572.57,214.58 573.86,211.46 573.60,209.23 572.45,208.38"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="572.57,214.58 584.27,194.32"/>
        <lane id=":C6_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="575.34,216.18 587.04,195.92"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="575.34,216.18 578.61,211.93"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="572.45,208.38 571.80,207.90 568.45,207.45"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="578.61,211.93 580.17,209.91 585.00,207.82 589.83,209.91 594.66,216.18"/>
    </edge>
    <edge id=":C6_c0" function="crossing" crossingEdges="C6C1 C1C6">
        <lane id=":C6_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="597.82,212.05 586.73,218.45"/>
    </edge>
    <edge id=":C6_c1" function="crossing" crossingEdges="C6D6 D6C6">
        <lane id=":C6_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="581.88,195.25 592.97,201.65"/>
    </edge>
    <edge id=":C6_c2" function="crossing" crossingEdges="C6C5 C5C6">
        <lane id=":C6_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="570.45,209.05 570.45,196.25"/>
    </edge>
    <edge id=":C6_c3" function="crossing" crossingEdges="C6B6 B6C6">
        <lane id=":C6_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="583.27,218.45 572.18,212.05"/>
    </edge>
    <edge id=":C6_w0" function="walkingarea">
        <lane id=":C6_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="582.27,220.18 584.00,221.18 586.00,221.18 587.73,220.18 586.82,218.87 585.91,218.08 585.00,217.82 584.09,218.08 583.18,218.87"/>
    </edge>
    <edge id=":C6_w1" function="walkingarea">
        <lane id=":C6_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="598.82,213.78 600.55,212.78 595.70,200.92 593.97,199.92 593.66,201.06 593.81,202.67 594.39,204.75 595.42,207.29 596.90,210.30"/>
    </edge>
    <edge id=":C6_w2" function="walkingarea">
        <lane id=":C6_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="582.88,193.52 581.15,192.52 568.45,194.25 568.45,196.25 572.42,196.17 575.77,195.95 578.49,195.57 580.58,195.04 582.04,194.35"/>
    </edge>
    <edge id=":C6_w3" function="walkingarea">
        <lane id=":C6_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="568.45,209.05 568.45,211.05 569.45,212.78 571.18,213.78 571.87,212.34 572.09,211.15 571.87,210.23 571.18,209.58 570.04,209.18"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="825.85,410.10 823.63,410.85 821.07,413.08 818.15,416.81 817.01,418.64"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="825.85,410.10 802.45,410.10"/>
        <lane id=":D1_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="825.85,406.90 802.45,406.90"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="825.85,406.90 822.83,406.18"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="817.01,418.64 814.88,422.03"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="822.83,406.18 821.90,405.95 817.84,403.12 813.65,398.39 809.34,391.77"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="814.88,388.57 818.15,393.79 821.07,397.52 823.63,399.75 825.85,400.50"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="814.88,388.57 818.50,396.93 819.71,405.30 818.50,413.67 814.88,422.03"/>
        <lane id=":D1_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="812.11,390.17 815.39,397.73 816.48,405.30 815.39,412.87 812.11,420.43"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="812.11,390.17 815.13,397.49 814.53,402.72 810.30,405.85 802.45,406.90"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="802.45,400.50 805.80,400.05 807.60,398.72 807.76,397.30"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="802.45,400.50 825.85,400.50"/>
        <lane id=":D1_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="802.45,403.70 825.85,403.70"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="802.45,403.70 807.76,404.41"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="807.76,397.30 807.86,396.49 806.57,393.37"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="807.76,404.41 810.30,404.75 814.53,407.88 815.13,413.11 812.11,420.43"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="806.57,417.23 807.86,414.11 807.60,411.88 805.80,410.55 802.45,410.10"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="806.57,417.23 809.15,411.27 810.01,405.30 809.15,399.33 806.57,393.37"/>
        <lane id=":D1_13_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="809.34,418.83 812.27,412.07 813.25,405.30 812.27,398.53 809.34,391.77"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="809.34,418.83 813.65,412.21 817.84,407.48 821.90,404.65 825.85,403.70"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="823.85,398.90 823.85,411.70"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1D6 D6D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="806.18,395.90 817.27,389.50"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="804.45,411.70 804.45,398.90"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="817.27,421.10 806.18,414.70"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="816.27,422.83 818.00,423.83 825.85,413.70 825.85,411.70 824.71,412.01 823.38,412.94 821.88,414.48 820.19,416.65 818.32,419.43"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="825.85,398.90 825.85,396.90 818.00,386.77 816.27,387.77 818.32,391.17 820.19,393.95 821.88,396.12 823.38,397.66 824.71,398.59"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="805.18,394.17 803.45,395.17 802.45,396.90 802.45,398.90 804.04,398.77 805.18,398.37 805.87,397.72 806.09,396.80 805.87,395.61"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="802.45,411.70 802.45,413.70 803.45,415.43 805.18,416.43 805.87,414.99 806.09,413.80 805.87,412.88 805.18,412.23 804.04,411.83"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="642.77,717.61 641.01,716.06 637.79,714.96 633.11,714.30 630.95,714.22"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="642.77,717.61 631.07,697.34"/>
        <lane id=":D2_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="645.54,716.01 633.84,695.74"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="645.54,716.01 644.65,713.02"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="630.95,714.22 626.95,714.07"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="644.65,713.02 644.38,712.12 644.81,707.17 646.81,701.18 650.39,694.14"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="655.93,697.34 653.05,702.78 651.27,707.17 650.62,710.52 651.08,712.81"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="655.93,697.34 650.50,704.66 643.86,709.89 636.01,713.03 626.95,714.07"/>
        <lane id=":D2_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="653.16,695.74 648.25,702.36 642.24,707.09 635.14,709.93 626.95,710.87"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="653.16,695.74 648.33,702.02 643.50,704.11 638.67,702.02 633.84,695.74"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="639.38,692.54 641.44,695.22 643.50,696.11 644.81,695.54"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="639.38,692.54 651.08,712.81"/>
        <lane id=":D2_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="636.61,694.14 648.31,714.41"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="636.61,694.14 638.65,699.10"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="644.81,695.54 645.56,695.22 647.62,692.54"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="638.65,699.10 639.63,701.46 639.03,706.69 634.80,709.83 626.95,710.87"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="626.95,704.47 630.30,704.03 632.10,702.69 632.36,700.46 631.07,697.34"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="626.95,704.47 633.41,703.73 639.01,701.49 643.74,697.76 647.62,692.54"/>
        <lane id=":D2_13_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="626.95,707.67 634.28,706.83 640.62,704.29 645.99,700.06 650.39,694.14"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="626.95,707.67 634.84,708.10 641.03,709.36 645.52,711.46 648.31,714.41"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2E2 E2D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="651.47,710.27 640.38,716.67"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="645.23,693.47 656.32,699.87"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="630.68,699.87 641.77,693.47"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="628.95,715.67 628.95,702.87"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="626.95,715.67 626.95,717.67 639.65,719.41 641.38,718.41 640.54,717.57 639.08,716.89 636.99,716.36 634.27,715.98 630.92,715.75"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="652.47,712.01 654.20,711.01 659.05,699.14 657.32,698.14 655.40,701.62 653.92,704.63 652.89,707.17 652.31,709.25 652.16,710.86"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="646.23,691.74 644.50,690.74 642.50,690.74 640.77,691.74 641.68,693.06 642.59,693.85 643.50,694.11 644.41,693.85 645.32,693.06"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="629.68,698.14 627.95,699.14 626.95,700.87 626.95,702.87 628.54,702.74 629.68,702.35 630.37,701.69 630.59,700.77 630.37,699.59"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="309.05,714.07 302.89,714.30 298.21,714.96 294.99,716.06 293.23,717.61"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="309.05,714.07 299.99,713.03 292.14,709.89 285.50,704.66 280.07,697.34"/>
        <lane id=":D3_1_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="309.05,710.87 300.86,709.93 293.76,707.09 287.75,702.36 282.84,695.74"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="309.05,710.87 301.20,709.83 296.97,706.69 296.37,701.46 299.39,694.14"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="304.93,697.34 303.64,700.46 303.90,702.69 305.05,703.54"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="304.93,697.34 293.23,717.61"/>
        <lane id=":D3_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="302.16,695.74 290.46,716.01"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="302.16,695.74 298.89,699.99"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="305.05,703.54 305.70,704.03 309.05,704.47"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="298.89,699.99 297.33,702.02 292.50,704.11 287.67,702.02 282.84,695.74"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="288.38,692.54 290.44,695.22 292.50,696.11 294.56,695.22 296.62,692.54"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="288.38,692.54 292.26,697.76 296.99,701.49 302.59,703.73 309.05,704.47"/>
        <lane id=":D3_9_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="285.61,694.14 290.01,700.06 295.38,704.29 301.72,706.83 309.05,707.67"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="285.61,694.14 289.19,701.18 291.19,707.17 291.62,712.12 290.46,716.01"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="284.92,712.81 285.38,710.52 284.73,707.17 282.95,702.78 281.94,700.88"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="284.92,712.81 296.62,692.54"/>
        <lane id=":D3_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="287.69,714.41 299.39,694.14"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="287.69,714.41 289.83,712.15"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="281.94,700.88 280.07,697.34"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="289.83,712.15 290.48,711.46 294.97,709.36 301.16,708.10 309.05,707.67"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="307.05,702.87 307.05,715.67"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="294.23,693.47 305.32,699.87"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="279.68,699.87 290.77,693.47"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3E3 E3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="295.62,716.67 284.53,710.27"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="294.62,718.41 296.35,719.41 309.05,717.67 309.05,715.67 305.08,715.75 301.73,715.98 299.01,716.36 296.92,716.89 295.46,717.57"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="309.05,702.87 309.05,700.87 308.05,699.14 306.32,698.14 305.63,699.59 305.41,700.77 305.63,701.69 306.32,702.35 307.46,702.74"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="295.23,691.74 293.50,690.74 291.50,690.74 289.77,691.74 290.68,693.06 291.59,693.85 292.50,694.11 293.41,693.85 294.32,693.06"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="278.68,698.14 276.95,699.14 281.80,711.01 283.53,712.01 283.84,710.86 283.69,709.25 283.11,707.17 282.08,704.63 280.60,701.62"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="121.12,422.03 117.85,416.81 114.93,413.08 112.37,410.85 110.15,410.10"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="121.12,422.03 117.50,413.67 116.29,405.30 117.50,396.93 121.12,388.57"/>
        <lane id=":D4_1_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="123.89,420.43 120.61,412.87 119.52,405.30 120.61,397.73 123.89,390.17"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="123.89,420.43 120.87,413.11 121.47,407.88 125.70,404.75 133.55,403.70"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="133.55,410.10 130.20,410.55 128.40,411.88 128.24,413.30"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="133.55,410.10 110.15,410.10"/>
        <lane id=":D4_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="133.55,406.90 110.15,406.90"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="133.55,406.90 128.24,406.19"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="128.24,413.30 128.14,414.11 129.43,417.23"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="128.24,406.19 125.70,405.85 121.47,402.72 120.87,397.49 123.89,390.17"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="129.43,393.37 128.14,396.49 128.40,398.72 130.20,400.05 133.55,400.50"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="129.43,393.37 126.85,399.33 125.99,405.30 126.85,411.27 129.43,417.23"/>
        <lane id=":D4_9_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="126.66,391.77 123.73,398.53 122.75,405.30 123.73,412.07 126.66,418.83"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="126.66,391.77 122.35,398.39 118.16,403.12 114.10,405.95 110.15,406.90"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="110.15,400.50 112.37,399.75 114.93,397.52 117.85,393.79 118.99,391.96"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="110.15,400.50 133.55,400.50"/>
        <lane id=":D4_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="110.15,403.70 133.55,403.70"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="110.15,403.70 113.17,404.42"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="118.99,391.96 121.12,388.57"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="113.17,404.42 114.10,404.65 118.16,407.48 122.35,412.21 126.66,418.83"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="129.82,414.70 118.73,421.10"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="131.55,398.90 131.55,411.70"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4D5 D5D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="118.73,389.50 129.82,395.90"/>
    </edge>
    <edge id=":D4_c3" function="crossing" crossingEdges="D4E4 E4D4">
        <lane id=":D4_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="112.15,411.70 112.15,398.90"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="110.15,411.70 110.15,413.70 118.00,423.83 119.73,422.83 117.68,419.43 115.81,416.65 114.12,414.48 112.62,412.94 111.29,412.01"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="130.82,416.43 132.55,415.43 133.55,413.70 133.55,411.70 131.96,411.83 130.82,412.23 130.13,412.88 129.91,413.80 130.13,414.99"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="133.55,398.90 133.55,396.90 132.55,395.17 130.82,394.17 130.13,395.61 129.91,396.80 130.13,397.72 130.82,398.37 131.96,398.77"/>
    </edge>
    <edge id=":D4_w3" function="walkingarea">
        <lane id=":D4_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="119.73,387.77 118.00,386.77 110.15,396.90 110.15,398.90 111.29,398.59 112.62,397.66 114.12,396.12 115.81,393.95 117.68,391.17"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="296.62,118.06 294.56,115.38 292.50,114.49 291.19,115.06"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="296.62,118.06 284.92,97.79"/>
        <lane id=":D5_1_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="299.39,116.46 287.69,96.19"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="299.39,116.46 297.35,111.50"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="291.19,115.06 290.44,115.38 288.38,118.06"/>
    </edge>
    <edge id=":D5_17" function="internal">
        <lane id=":D5_17_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="297.35,111.50 296.37,109.14 296.97,103.91 301.20,100.77 309.05,99.72"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="309.05,106.12 305.70,106.57 303.90,107.91 303.64,110.14 304.93,113.26"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="309.05,106.12 302.59,106.87 296.99,109.11 292.26,112.84 288.38,118.06"/>
        <lane id=":D5_5_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="309.05,102.92 301.72,103.77 295.38,106.31 290.01,110.54 285.61,116.46"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="309.05,102.92 301.16,102.50 294.97,101.24 290.48,99.14 287.69,96.19"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="293.23,92.99 294.99,94.54 298.21,95.64 302.89,96.30 305.05,96.38"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="293.23,92.99 304.93,113.26"/>
        <lane id=":D5_9_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="290.46,94.59 302.16,114.86"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="290.46,94.59 291.35,97.57"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="305.05,96.38 309.05,96.52"/>
    </edge>
    <edge id=":D5_19" function="internal">
        <lane id=":D5_19_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="291.35,97.57 291.62,98.48 291.19,103.42 289.19,109.42 285.61,116.46"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="280.07,113.26 282.95,107.82 284.73,103.42 285.38,100.08 284.92,97.79"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="280.07,113.26 285.50,105.94 292.14,100.71 299.99,97.57 309.05,96.52"/>
        <lane id=":D5_13_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="282.84,114.86 287.75,108.24 293.76,103.51 300.86,100.67 309.05,99.72"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="282.84,114.86 287.67,108.58 292.50,106.49 297.33,108.58 302.16,114.86"/>
    </edge>
    <edge id=":D5_c0" function="crossing" crossingEdges="D5C5 C5D5">
        <lane id=":D5_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="305.32,110.72 294.23,117.12"/>
    </edge>
    <edge id=":D5_c1" function="crossing" crossingEdges="D5D6 D6D5">
        <lane id=":D5_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="307.05,94.92 307.05,107.72"/>
    </edge>
    <edge id=":D5_c2" function="crossing" crossingEdges="D5E5 E5D5">
        <lane id=":D5_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="284.53,100.32 295.62,93.92"/>
    </edge>
    <edge id=":D5_c3" function="crossing" crossingEdges="D5D4 D4D5">
        <lane id=":D5_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="290.77,117.12 279.68,110.72"/>
    </edge>
    <edge id=":D5_w0" function="walkingarea">
        <lane id=":D5_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="289.77,118.86 291.50,119.86 293.50,119.86 295.23,118.86 294.32,117.54 293.41,116.75 292.50,116.49 291.59,116.75 290.68,117.54"/>
    </edge>
    <edge id=":D5_w1" function="walkingarea">
        <lane id=":D5_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="306.32,112.46 308.05,111.46 309.05,109.72 309.05,107.72 307.46,107.86 306.32,108.25 305.63,108.91 305.41,109.83 305.63,111.01"/>
    </edge>
    <edge id=":D5_w2" function="walkingarea">
        <lane id=":D5_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="309.05,94.92 309.05,92.92 296.35,91.19 294.62,92.19 295.46,93.03 296.92,93.71 299.01,94.24 301.73,94.62 305.08,94.85"/>
    </edge>
    <edge id=":D5_w3" function="walkingarea">
        <lane id=":D5_w3_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="283.53,98.59 281.80,99.59 276.95,111.46 278.68,112.46 280.60,108.98 282.08,105.97 283.11,103.42 283.69,101.35 283.84,99.74"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="647.62,118.06 645.56,115.38 643.50,114.49 641.44,115.38 639.38,118.06"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" disallow="pedestrian" speed="13.00" length="25.06" width="3.20" shape="647.62,118.06 643.74,112.84 639.01,109.11 633.41,106.87 626.95,106.12"/>
        <lane id=":D6_1_1" index="1" disallow="pedestrian" speed="13.00" length="28.42" width="3.20" shape="650.39,116.46 645.99,110.54 640.62,106.31 634.28,103.77 626.95,102.92"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" disallow="pedestrian" speed="12.93" length="23.23" width="3.20" shape="650.39,116.46 646.81,109.42 644.81,103.42 644.38,98.48 645.54,94.59"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" disallow="pedestrian" speed="11.00" length="12.63" width="3.20" shape="651.08,97.79 650.62,100.08 651.27,103.42 653.05,107.82 654.06,109.72"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="651.08,97.79 639.38,118.06"/>
        <lane id=":D6_5_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="648.31,96.19 636.61,116.46"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" disallow="pedestrian" speed="12.93" length="3.11" width="3.20" shape="648.31,96.19 646.17,98.45"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" disallow="pedestrian" speed="11.00" length="4.00" width="3.20" shape="654.06,109.72 655.93,113.26"/>
    </edge>
    <edge id=":D6_17" function="internal">
        <lane id=":D6_17_0" index="0" disallow="pedestrian" speed="12.93" length="20.12" width="3.20" shape="646.17,98.45 645.52,99.14 641.03,101.24 634.84,102.50 626.95,102.92"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" disallow="pedestrian" speed="11.00" length="16.64" width="3.20" shape="626.95,96.52 633.11,96.30 637.79,95.64 641.01,94.54 642.77,92.99"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="626.95,96.52 636.01,97.57 643.86,100.71 650.50,105.94 655.93,113.26"/>
        <lane id=":D6_9_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="626.95,99.72 635.14,100.67 642.24,103.51 648.25,108.24 653.16,114.86"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="626.95,99.72 634.80,100.77 639.03,103.91 639.63,109.14 636.61,116.46"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="631.07,113.26 632.36,110.14 632.10,107.91 630.95,107.06"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="631.07,113.26 642.77,92.99"/>
        <lane id=":D6_13_1" index="1" disallow="pedestrian" speed="13.00" length="23.40" width="3.20" shape="633.84,114.86 645.54,94.59"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" disallow="pedestrian" speed="9.14" length="5.36" width="3.20" shape="633.84,114.86 637.11,110.61"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="630.95,107.06 630.30,106.57 626.95,106.12"/>
    </edge>
    <edge id=":D6_19" function="internal">
        <lane id=":D6_19_0" index="0" disallow="pedestrian" speed="9.14" length="21.00" width="3.20" shape="637.11,110.61 638.67,108.58 643.50,106.49 648.33,108.58 653.16,114.86"/>
    </edge>
    <edge id=":D6_c0" function="crossing" crossingEdges="D6D1 D1D6">
        <lane id=":D6_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="656.32,110.72 645.23,117.12"/>
    </edge>
    <edge id=":D6_c1" function="crossing" crossingEdges="D6E6 E6D6">
        <lane id=":D6_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="640.38,93.92 651.47,100.32"/>
    </edge>
    <edge id=":D6_c2" function="crossing" crossingEdges="D6D5 D5D6">
        <lane id=":D6_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="628.95,107.72 628.95,94.92"/>
    </edge>
    <edge id=":D6_c3" function="crossing" crossingEdges="D6C6 C6D6">
        <lane id=":D6_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="641.77,117.12 630.68,110.72"/>
    </edge>
    <edge id=":D6_w0" function="walkingarea">
        <lane id=":D6_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="640.77,118.86 642.50,119.86 644.50,119.86 646.23,118.86 645.32,117.54 644.41,116.75 643.50,116.49 642.59,116.75 641.68,117.54"/>
    </edge>
    <edge id=":D6_w1" function="walkingarea">
        <lane id=":D6_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="657.32,112.46 659.05,111.46 654.20,99.59 652.47,98.59 652.16,99.74 652.31,101.35 652.89,103.42 653.92,105.97 655.40,108.98"/>
    </edge>
    <edge id=":D6_w2" function="walkingarea">
        <lane id=":D6_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.19" width="4.00" shape="641.38,92.19 639.65,91.19 626.95,92.92 626.95,94.92 630.92,94.85 634.27,94.62 636.99,94.24 639.08,93.71 640.54,93.03"/>
    </edge>
    <edge id=":D6_w3" function="walkingarea">
        <lane id=":D6_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="626.95,107.72 626.95,109.72 627.95,111.46 629.68,112.46 630.37,111.01 630.59,109.83 630.37,108.91 629.68,108.25 628.54,107.86"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="931.88,388.57 935.50,396.93 936.71,405.30 935.50,413.67 931.88,422.03"/>
        <lane id=":E1_0_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="929.11,390.17 932.39,397.73 933.48,405.30 932.39,412.87 929.11,420.43"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" disallow="pedestrian" speed="9.14" length="9.45" width="3.20" shape="929.11,390.17 932.13,397.49 931.95,399.01"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" disallow="pedestrian" speed="9.14" length="16.91" width="3.20" shape="931.95,399.01 931.53,402.72 927.30,405.85 919.45,406.90"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="919.45,400.50 922.80,400.05 924.60,398.72 924.86,396.49 923.57,393.37"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="919.45,403.70 927.30,404.75 931.53,407.88 932.13,413.11 929.11,420.43"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="923.57,417.23 924.86,414.11 924.60,411.88 923.45,411.03"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" disallow="pedestrian" speed="13.00" length="21.03" width="3.20" shape="923.57,417.23 926.15,411.27 927.01,405.30 926.15,399.33 925.17,397.06"/>
        <lane id=":E1_6_1" index="1" disallow="pedestrian" speed="13.00" length="24.39" width="3.20" shape="926.34,418.83 929.27,412.07 930.25,405.30 929.27,398.53 927.94,395.46"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="923.45,411.03 922.80,410.55 919.45,410.10"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="925.17,397.06 923.57,393.37"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="927.94,395.46 926.34,391.77"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1E6 E6E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="923.18,395.90 934.27,389.50"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="921.45,411.70 921.45,398.90"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1E2 E2E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="934.27,421.10 923.18,414.70"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="1.00" length="23.30" width="4.00" shape="933.27,422.83 935.00,423.83 937.08,418.68 938.33,412.30 938.75,405.30 938.33,398.30 937.08,391.92 935.00,386.77 933.27,387.77 936.08,393.61 937.77,399.46 938.33,405.30 937.77,411.14 936.08,416.99"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="922.18,394.17 920.45,395.17 919.45,396.90 919.45,398.90 921.04,398.77 922.18,398.37 922.87,397.72 923.09,396.80 922.87,395.61"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="919.45,411.70 919.45,413.70 920.45,415.43 922.18,416.43 922.87,414.99 923.09,413.80 922.87,412.88 922.18,412.23 921.04,411.83"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="714.43,798.67 709.00,805.99 702.36,811.22 694.51,814.35 685.45,815.40"/>
        <lane id=":E2_0_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="711.66,797.07 706.75,803.69 700.74,808.42 693.64,811.25 685.45,812.20"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" disallow="pedestrian" speed="9.14" length="9.45" width="3.20" shape="711.66,797.07 706.83,803.34 705.42,803.95"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" disallow="pedestrian" speed="9.14" length="16.91" width="3.20" shape="705.42,803.95 702.00,805.43 697.17,803.34 692.34,797.07"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="697.88,793.87 699.94,796.54 702.00,797.43 704.06,796.54 706.12,793.87"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="695.11,795.47 698.13,802.79 697.53,808.02 693.30,811.15 685.45,812.20"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="685.45,805.80 688.80,805.35 690.60,804.02 690.76,802.60"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" disallow="pedestrian" speed="13.00" length="21.03" width="3.20" shape="685.45,805.80 691.91,805.05 697.51,802.82 702.24,799.09 703.72,797.10"/>
        <lane id=":E2_6_1" index="1" disallow="pedestrian" speed="13.00" length="24.39" width="3.20" shape="685.45,809.00 692.78,808.15 699.12,805.62 704.49,801.39 706.49,798.70"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="690.76,802.60 690.86,801.79 689.57,798.67"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="703.72,797.10 706.12,793.87"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="706.49,798.70 708.89,795.47"/>
    </edge>
    <edge id=":E2_c0" function="crossing" crossingEdges="E2E1 E1E2">
        <lane id=":E2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="703.73,794.80 714.82,801.20"/>
    </edge>
    <edge id=":E2_c1" function="crossing" crossingEdges="E2D2 D2E2">
        <lane id=":E2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="689.18,801.20 700.27,794.80"/>
    </edge>
    <edge id=":E2_c2" function="crossing" crossingEdges="E2E3 E3E2">
        <lane id=":E2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="687.45,817.00 687.45,804.20"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="1.00" length="23.30" width="4.00" shape="685.45,817.00 685.45,819.00 690.95,818.23 697.11,816.12 703.37,812.98 709.23,809.12 714.13,804.85 717.55,800.47 715.82,799.47 712.16,804.82 707.94,809.21 703.16,812.62 697.82,815.05 691.92,816.51"/>
    </edge>
    <edge id=":E2_w1" function="walkingarea">
        <lane id=":E2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="704.73,793.07 703.00,792.07 701.00,792.07 699.27,793.07 700.18,794.38 701.09,795.17 702.00,795.43 702.91,795.17 703.82,794.38"/>
    </edge>
    <edge id=":E2_w2" function="walkingarea">
        <lane id=":E2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="688.18,799.47 686.45,800.47 685.45,802.20 685.45,804.20 687.04,804.07 688.18,803.67 688.87,803.02 689.09,802.10 688.87,800.91"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="250.55,815.40 241.49,814.35 233.64,811.22 227.00,805.99 221.57,798.67"/>
        <lane id=":E3_0_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="250.55,812.20 242.36,811.25 235.26,808.42 229.25,803.69 224.34,797.07"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" disallow="pedestrian" speed="9.14" length="9.45" width="3.20" shape="250.55,812.20 242.70,811.15 241.47,810.24"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" disallow="pedestrian" speed="9.14" length="16.91" width="3.20" shape="241.47,810.24 238.47,808.02 237.87,802.79 240.89,795.47"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="246.43,798.67 245.14,801.79 245.40,804.02 247.20,805.35 250.55,805.80"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="243.66,797.07 238.83,803.34 234.00,805.43 229.17,803.34 224.34,797.07"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="229.88,793.87 231.94,796.54 234.00,797.43 235.31,796.87"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" disallow="pedestrian" speed="13.00" length="21.03" width="3.20" shape="229.88,793.87 233.76,799.09 238.49,802.82 244.09,805.05 246.55,805.34"/>
        <lane id=":E3_6_1" index="1" disallow="pedestrian" speed="13.00" length="24.39" width="3.20" shape="227.11,795.47 231.51,801.39 236.88,805.62 243.22,808.15 246.55,808.54"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="235.31,796.87 236.06,796.54 238.12,793.87"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="246.55,805.34 250.55,805.80"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="246.55,808.54 250.55,809.00"/>
    </edge>
    <edge id=":E3_c0" function="crossing" crossingEdges="E3E2 E2E3">
        <lane id=":E3_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="248.55,804.20 248.55,817.00"/>
    </edge>
    <edge id=":E3_c1" function="crossing" crossingEdges="E3D3 D3E3">
        <lane id=":E3_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="235.73,794.80 246.82,801.20"/>
    </edge>
    <edge id=":E3_c2" function="crossing" crossingEdges="E3E4 E4E3">
        <lane id=":E3_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="221.18,801.20 232.27,794.80"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="1.00" length="23.30" width="4.00" shape="220.18,799.47 218.45,800.47 221.87,804.85 226.77,809.12 232.63,812.98 238.89,816.12 245.05,818.23 250.55,819.00 250.55,817.00 244.08,816.51 238.18,815.05 232.84,812.62 228.06,809.21 223.84,804.82"/>
    </edge>
    <edge id=":E3_w1" function="walkingarea">
        <lane id=":E3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="250.55,804.20 250.55,802.20 249.55,800.47 247.82,799.47 247.13,800.91 246.91,802.10 247.13,803.02 247.82,803.67 248.96,804.07"/>
    </edge>
    <edge id=":E3_w2" function="walkingarea">
        <lane id=":E3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="236.73,793.07 235.00,792.07 233.00,792.07 231.27,793.07 232.18,794.38 233.09,795.17 234.00,795.43 234.91,795.17 235.82,794.38"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="4.12,422.03 0.50,413.67 -0.71,405.30 0.50,396.93 4.12,388.57"/>
        <lane id=":E4_0_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="6.89,420.43 3.61,412.87 2.52,405.30 3.61,397.73 6.89,390.17"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" disallow="pedestrian" speed="9.14" length="9.45" width="3.20" shape="6.89,420.43 3.87,413.11 4.05,411.59"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" disallow="pedestrian" speed="9.14" length="16.91" width="3.20" shape="4.05,411.59 4.47,407.88 8.70,404.75 16.55,403.70"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="16.55,410.10 13.20,410.55 11.40,411.88 11.14,414.11 12.43,417.23"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="16.55,406.90 8.70,405.85 4.47,402.72 3.87,397.49 6.89,390.17"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="12.43,393.37 11.14,396.49 11.40,398.72 12.55,399.57"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" disallow="pedestrian" speed="13.00" length="21.03" width="3.20" shape="12.43,393.37 9.85,399.33 8.99,405.30 9.85,411.27 10.83,413.54"/>
        <lane id=":E4_6_1" index="1" disallow="pedestrian" speed="13.00" length="24.39" width="3.20" shape="9.66,391.77 6.73,398.53 5.75,405.30 6.73,412.07 8.06,415.14"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="12.55,399.57 13.20,400.05 16.55,400.50"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="10.83,413.54 12.43,417.23"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="8.06,415.14 9.66,418.83"/>
    </edge>
    <edge id=":E4_c0" function="crossing" crossingEdges="E4E3 E3E4">
        <lane id=":E4_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="12.82,414.70 1.73,421.10"/>
    </edge>
    <edge id=":E4_c1" function="crossing" crossingEdges="E4D4 D4E4">
        <lane id=":E4_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="14.55,398.90 14.55,411.70"/>
    </edge>
    <edge id=":E4_c2" function="crossing" crossingEdges="E4E5 E5E4">
        <lane id=":E4_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="1.73,389.50 12.82,395.90"/>
    </edge>
    <edge id=":E4_w0" function="walkingarea">
        <lane id=":E4_w0_0" index="0" allow="pedestrian" speed="1.00" length="23.30" width="4.00" shape="2.73,387.77 1.00,386.77 -1.08,391.92 -2.33,398.30 -2.75,405.30 -2.33,412.30 -1.08,418.68 1.00,423.83 2.73,422.83 -0.08,416.99 -1.77,411.14 -2.33,405.30 -1.77,399.46 -0.08,393.61"/>
    </edge>
    <edge id=":E4_w1" function="walkingarea">
        <lane id=":E4_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="13.82,416.43 15.55,415.43 16.55,413.70 16.55,411.70 14.96,411.83 13.82,412.23 13.13,412.88 12.91,413.80 13.13,414.99"/>
    </edge>
    <edge id=":E4_w2" function="walkingarea">
        <lane id=":E4_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="16.55,398.90 16.55,396.90 15.55,395.17 13.82,394.17 13.13,395.61 12.91,396.80 13.13,397.72 13.82,398.37 14.96,398.77"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="238.12,16.73 236.06,14.06 234.00,13.17 231.94,14.06 229.88,16.73"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="240.89,15.13 237.87,7.81 238.47,2.58 242.70,-0.55 250.55,-1.60"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="250.55,4.80 247.20,5.25 245.40,6.58 245.24,8.00"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" disallow="pedestrian" speed="13.00" length="21.03" width="3.20" shape="250.55,4.80 244.09,5.55 238.49,7.78 233.76,11.51 232.28,13.50"/>
        <lane id=":E5_3_1" index="1" disallow="pedestrian" speed="13.00" length="24.39" width="3.20" shape="250.55,1.60 243.22,2.45 236.88,4.98 231.51,9.21 229.51,11.90"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="245.24,8.00 245.14,8.81 246.43,11.93"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="232.28,13.50 229.88,16.73"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="229.51,11.90 227.11,15.13"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="221.57,11.93 227.00,4.61 233.64,-0.62 241.49,-3.75 250.55,-4.80"/>
        <lane id=":E5_5_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="224.34,13.53 229.25,6.91 235.26,2.18 242.36,-0.65 250.55,-1.60"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" disallow="pedestrian" speed="9.14" length="9.45" width="3.20" shape="224.34,13.53 229.17,7.26 230.58,6.65"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" disallow="pedestrian" speed="9.14" length="16.91" width="3.20" shape="230.58,6.65 234.00,5.17 238.83,7.26 243.66,13.53"/>
    </edge>
    <edge id=":E5_c0" function="crossing" crossingEdges="E5D5 D5E5">
        <lane id=":E5_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="246.82,9.40 235.73,15.80"/>
    </edge>
    <edge id=":E5_c1" function="crossing" crossingEdges="E5E6 E6E5">
        <lane id=":E5_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="248.55,-6.40 248.55,6.40"/>
    </edge>
    <edge id=":E5_c2" function="crossing" crossingEdges="E5E4 E4E5">
        <lane id=":E5_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="232.27,15.80 221.18,9.40"/>
    </edge>
    <edge id=":E5_w0" function="walkingarea">
        <lane id=":E5_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="231.27,17.53 233.00,18.53 235.00,18.53 236.73,17.53 235.82,16.22 234.91,15.43 234.00,15.17 233.09,15.43 232.18,16.22"/>
    </edge>
    <edge id=":E5_w1" function="walkingarea">
        <lane id=":E5_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="247.82,11.13 249.55,10.13 250.55,8.40 250.55,6.40 248.96,6.53 247.82,6.93 247.13,7.58 246.91,8.50 247.13,9.69"/>
    </edge>
    <edge id=":E5_w2" function="walkingarea">
        <lane id=":E5_w2_0" index="0" allow="pedestrian" speed="1.00" length="23.30" width="4.00" shape="250.55,-6.40 250.55,-8.40 245.05,-7.63 238.89,-5.52 232.62,-2.38 226.77,1.48 221.87,5.75 218.45,10.13 220.18,11.13 223.84,5.78 228.06,1.39 232.84,-2.02 238.18,-4.45 244.08,-5.91"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" width="3.20" shape="706.12,16.73 704.06,14.06 702.00,13.17 700.69,13.73"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" disallow="pedestrian" speed="13.00" length="21.03" width="3.20" shape="706.12,16.73 702.24,11.51 697.51,7.78 691.91,5.55 689.45,5.26"/>
        <lane id=":E6_1_1" index="1" disallow="pedestrian" speed="13.00" length="24.39" width="3.20" shape="708.89,15.13 704.49,9.21 699.12,4.98 692.78,2.45 689.45,2.06"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" width="3.20" shape="700.69,13.73 699.94,14.06 697.88,16.73"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="689.45,5.26 685.45,4.80"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" disallow="pedestrian" speed="13.00" length="4.03" width="3.20" shape="689.45,2.06 685.45,1.60"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" disallow="pedestrian" speed="13.00" length="35.14" width="3.20" shape="685.45,-4.80 694.51,-3.75 702.36,-0.62 709.00,4.61 714.43,11.93"/>
        <lane id=":E6_3_1" index="1" disallow="pedestrian" speed="13.00" length="31.78" width="3.20" shape="685.45,-1.60 693.64,-0.65 700.74,2.18 706.75,6.91 711.66,13.53"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" disallow="pedestrian" speed="9.14" length="9.45" width="3.20" shape="685.45,-1.60 693.30,-0.55 694.53,0.36"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" disallow="pedestrian" speed="9.14" length="16.91" width="3.20" shape="694.53,0.36 697.53,2.58 698.13,7.81 695.11,15.13"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="689.57,11.93 690.86,8.81 690.60,6.58 688.80,5.25 685.45,4.80"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" disallow="pedestrian" speed="9.14" length="26.36" width="3.20" shape="692.34,13.53 697.17,7.26 702.00,5.17 706.83,7.26 711.66,13.53"/>
    </edge>
    <edge id=":E6_c0" function="crossing" crossingEdges="E6E1 E1E6">
        <lane id=":E6_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="714.82,9.40 703.73,15.80"/>
    </edge>
    <edge id=":E6_c1" function="crossing" crossingEdges="E6E5 E5E6">
        <lane id=":E6_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="687.45,6.40 687.45,-6.40"/>
    </edge>
    <edge id=":E6_c2" function="crossing" crossingEdges="E6D6 D6E6">
        <lane id=":E6_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="700.27,15.80 689.18,9.40"/>
    </edge>
    <edge id=":E6_w0" function="walkingarea">
        <lane id=":E6_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="699.27,17.53 701.00,18.53 703.00,18.53 704.73,17.53 703.82,16.22 702.91,15.43 702.00,15.17 701.09,15.43 700.18,16.22"/>
    </edge>
    <edge id=":E6_w1" function="walkingarea">
        <lane id=":E6_w1_0" index="0" allow="pedestrian" speed="1.00" length="23.30" width="4.00" shape="715.82,11.13 717.55,10.13 714.13,5.75 709.23,1.48 703.37,-2.38 697.11,-5.52 690.95,-7.63 685.45,-8.40 685.45,-6.40 691.92,-5.91 697.82,-4.45 703.16,-2.02 707.94,1.39 712.16,5.78"/>
    </edge>
    <edge id=":E6_w2" function="walkingarea">
        <lane id=":E6_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="685.45,6.40 685.45,8.40 686.45,10.13 688.18,11.13 688.87,9.69 689.09,8.50 688.87,7.58 688.18,6.93 687.04,6.53"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="484.55,397.90 568.45,397.90"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="484.55,400.50 568.45,400.50"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="484.55,403.70 568.45,403.70"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="482.68,415.93 524.63,488.59"/>
        <lane id="A1B2_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="480.43,417.23 522.38,489.89"/>
        <lane id="A1B2_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="477.66,418.83 519.61,491.49"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="466.13,423.33 424.18,495.99"/>
        <lane id="A1B3_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="463.88,422.03 421.93,494.69"/>
        <lane id="A1B3_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="461.11,420.43 419.16,493.09"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="451.45,412.70 367.55,412.70"/>
        <lane id="A1B4_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="451.45,410.10 367.55,410.10"/>
        <lane id="A1B4_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="451.45,406.90 367.55,406.90"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="453.32,394.67 411.37,322.01"/>
        <lane id="A1B5_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="455.57,393.37 413.62,320.71"/>
        <lane id="A1B5_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="458.34,391.77 416.39,319.11"/>
    </edge>
    <edge id="A1B6" from="A1" to="B6" priority="-1">
        <lane id="A1B6_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="469.87,387.27 511.82,314.61"/>
        <lane id="A1B6_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="472.12,388.57 514.07,315.91"/>
        <lane id="A1B6_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="474.89,390.17 516.84,317.51"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="568.45,412.70 484.55,412.70"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="568.45,410.10 484.55,410.10"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="568.45,406.90 484.55,406.90"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="583.13,423.33 541.18,495.99"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="580.88,422.03 538.93,494.69"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="578.11,420.43 536.16,493.09"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="570.32,394.67 528.37,322.01"/>
        <lane id="B1B6_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="572.57,393.37 530.62,320.71"/>
        <lane id="B1B6_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="575.34,391.77 533.39,319.11"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="591.85,397.90 685.45,397.90"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="591.85,400.50 685.45,400.50"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="591.85,403.70 685.45,403.70"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="511.82,495.99 469.87,423.33"/>
        <lane id="B2A1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="514.07,494.69 472.12,422.03"/>
        <lane id="B2A1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="516.84,493.09 474.89,420.43"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="528.37,488.59 570.32,415.93"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="530.62,489.89 572.57,417.23"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="533.39,491.49 575.34,418.83"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="509.95,514.02 426.05,514.02"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="509.95,511.42 426.05,511.42"/>
        <lane id="B2B3_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="509.95,508.22 426.05,508.22"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="536.33,508.86 583.13,589.92"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="534.08,510.16 580.88,591.22"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="531.31,511.76 578.11,592.82"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="411.37,488.59 453.32,415.93"/>
        <lane id="B3A1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="413.62,489.89 455.57,417.23"/>
        <lane id="B3A1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="416.39,491.49 458.34,418.83"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="426.05,499.22 509.95,499.22"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="426.05,501.82 509.95,501.82"/>
        <lane id="B3B2_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="426.05,505.02 509.95,505.02"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="394.82,495.99 352.87,423.33"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="397.07,494.69 355.12,422.03"/>
        <lane id="B3B4_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="399.84,493.09 357.89,420.43"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="412.48,516.26 365.68,597.32"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="410.23,514.96 363.43,596.02"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="407.46,513.36 360.66,594.42"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="367.55,397.90 451.45,397.90"/>
        <lane id="B4A1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="367.55,400.50 451.45,400.50"/>
        <lane id="B4A1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="367.55,403.70 451.45,403.70"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="365.68,415.93 407.63,488.59"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="363.43,417.23 405.38,489.89"/>
        <lane id="B4B3_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="360.66,418.83 402.61,491.49"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="352.87,387.27 394.82,314.61"/>
        <lane id="B4B5_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="355.12,388.57 397.07,315.91"/>
        <lane id="B4B5_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="357.89,390.17 399.84,317.51"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="344.15,412.70 250.55,412.70"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="344.15,410.10 250.55,410.10"/>
        <lane id="B4C4_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="344.15,406.90 250.55,406.90"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="424.18,314.61 466.13,387.27"/>
        <lane id="B5A1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="421.93,315.91 463.88,388.57"/>
        <lane id="B5A1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="419.16,317.51 461.11,390.17"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="407.63,322.01 365.68,394.67"/>
        <lane id="B5B4_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="405.38,320.71 363.43,393.37"/>
        <lane id="B5B4_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="402.61,319.11 360.66,391.77"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="426.05,296.57 509.95,296.57"/>
        <lane id="B5B6_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="426.05,299.17 509.95,299.17"/>
        <lane id="B5B6_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="426.05,302.37 509.95,302.37"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="399.67,301.74 352.87,220.68"/>
        <lane id="B5C5_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="401.92,300.44 355.12,219.38"/>
        <lane id="B5C5_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="404.69,298.84 357.89,217.78"/>
    </edge>
    <edge id="B6A1" from="B6" to="A1" priority="-1">
        <lane id="B6A1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="524.63,322.01 482.68,394.67"/>
        <lane id="B6A1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="522.38,320.71 480.43,393.37"/>
        <lane id="B6A1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="519.61,319.11 477.66,391.77"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="541.18,314.61 583.13,387.27"/>
        <lane id="B6B1_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="538.93,315.91 580.88,388.57"/>
        <lane id="B6B1_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="536.16,317.51 578.11,390.17"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" allow="pedestrian" speed="13.00" length="83.90" width="2.00" shape="509.95,311.37 426.05,311.37"/>
        <lane id="B6B5_1" index="1" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="509.95,308.77 426.05,308.77"/>
        <lane id="B6B5_2" index="2" disallow="pedestrian" speed="13.00" length="83.90" width="3.20" shape="509.95,305.57 426.05,305.57"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="523.52,294.34 570.32,213.28"/>
        <lane id="B6C6_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="525.77,295.64 572.57,214.58"/>
        <lane id="B6C6_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="528.54,297.24 575.34,216.18"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="685.45,412.70 591.85,412.70"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="685.45,410.10 591.85,410.10"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="685.45,406.90 591.85,406.90"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="700.13,423.33 599.68,597.32"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="697.88,422.03 597.43,596.02"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="695.11,420.43 594.66,594.42"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="687.32,394.67 586.87,220.68"/>
        <lane id="C1C6_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="689.57,393.37 589.12,219.38"/>
        <lane id="C1C6_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="692.34,391.77 591.89,217.78"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="708.85,397.90 802.45,397.90"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="708.85,400.50 802.45,400.50"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="708.85,403.70 802.45,403.70"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="570.32,597.32 523.52,516.26"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="572.57,596.02 525.77,514.96"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="575.34,594.42 528.54,513.36"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="586.87,589.92 687.32,415.93"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="589.12,591.22 689.57,417.23"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="591.89,592.82 692.34,418.83"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="568.45,615.35 367.55,615.35"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="568.45,612.75 367.55,612.75"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="568.45,609.55 367.55,609.55"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="594.83,610.18 641.63,691.24"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="592.58,611.48 639.38,692.54"/>
        <lane id="C2D2_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="589.81,613.08 636.61,694.14"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="352.87,589.92 399.67,508.86"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="355.12,591.22 401.92,510.16"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="357.89,592.82 404.69,511.76"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="367.55,600.55 568.45,600.55"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="367.55,603.15 568.45,603.15"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="367.55,606.35 568.45,606.35"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="336.32,597.32 235.87,423.33"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="338.57,596.02 238.12,422.03"/>
        <lane id="C3C4_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="341.34,594.42 240.89,420.43"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="353.98,617.58 307.18,698.64"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="351.73,616.28 304.93,697.34"/>
        <lane id="C3D3_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="348.96,614.68 302.16,695.74"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="250.55,397.90 344.15,397.90"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="250.55,400.50 344.15,400.50"/>
        <lane id="C4B4_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="250.55,403.70 344.15,403.70"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="248.68,415.93 349.13,589.92"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="246.43,417.23 346.88,591.22"/>
        <lane id="C4C3_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="243.66,418.83 344.11,592.82"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="235.87,387.27 336.32,213.28"/>
        <lane id="C4C5_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="238.12,388.57 338.57,214.58"/>
        <lane id="C4C5_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="240.89,390.17 341.34,216.18"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="227.15,412.70 133.55,412.70"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="227.15,410.10 133.55,410.10"/>
        <lane id="C4D4_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="227.15,406.90 133.55,406.90"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="365.68,213.28 412.48,294.34"/>
        <lane id="C5B5_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="363.43,214.58 410.23,295.64"/>
        <lane id="C5B5_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="360.66,216.18 407.46,297.24"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="349.13,220.68 248.68,394.67"/>
        <lane id="C5C4_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="346.88,219.38 246.43,393.37"/>
        <lane id="C5C4_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="344.11,217.78 243.66,391.77"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="367.55,195.25 568.45,195.25"/>
        <lane id="C5C6_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="367.55,197.85 568.45,197.85"/>
        <lane id="C5C6_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="367.55,201.05 568.45,201.05"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="341.17,200.42 294.37,119.36"/>
        <lane id="C5D5_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="343.42,199.12 296.62,118.06"/>
        <lane id="C5D5_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="346.19,197.52 299.39,116.46"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="583.13,220.68 536.33,301.74"/>
        <lane id="C6B6_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="580.88,219.38 534.08,300.44"/>
        <lane id="C6B6_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="578.11,217.78 531.31,298.84"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="599.68,213.28 700.13,387.27"/>
        <lane id="C6C1_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="597.43,214.58 697.88,388.57"/>
        <lane id="C6C1_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="594.66,216.18 695.11,390.17"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" allow="pedestrian" speed="13.00" length="200.90" width="2.00" shape="568.45,210.05 367.55,210.05"/>
        <lane id="C6C5_1" index="1" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="568.45,207.45 367.55,207.45"/>
        <lane id="C6C5_2" index="2" disallow="pedestrian" speed="13.00" length="200.90" width="3.20" shape="568.45,204.25 367.55,204.25"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="582.02,193.02 628.82,111.96"/>
        <lane id="C6D6_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="584.27,194.32 631.07,113.26"/>
        <lane id="C6D6_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="587.04,195.92 633.84,114.86"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="802.45,412.70 708.85,412.70"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="802.45,410.10 708.85,410.10"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="802.45,406.90 708.85,406.90"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="817.13,423.33 658.18,698.64"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="814.88,422.03 655.93,697.34"/>
        <lane id="D1D2_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="812.11,420.43 653.16,695.74"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="804.32,394.67 645.37,119.36"/>
        <lane id="D1D6_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="806.57,393.37 647.62,118.06"/>
        <lane id="D1D6_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="809.34,391.77 650.39,116.46"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="825.85,397.90 919.45,397.90"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="825.85,400.50 919.45,400.50"/>
        <lane id="D1E1_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="825.85,403.70 919.45,403.70"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="628.82,698.64 582.02,617.58"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="631.07,697.34 584.27,616.28"/>
        <lane id="D2C2_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="633.84,695.74 587.04,614.68"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="645.37,691.24 804.32,415.93"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="647.62,692.54 806.57,417.23"/>
        <lane id="D2D1_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="650.39,694.14 809.34,418.83"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="626.95,716.67 309.05,716.67"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="626.95,714.07 309.05,714.07"/>
        <lane id="D2D3_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="626.95,710.87 309.05,710.87"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="653.33,711.51 700.13,792.57"/>
        <lane id="D2E2_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="651.08,712.81 697.88,793.87"/>
        <lane id="D2E2_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="648.31,714.41 695.11,795.47"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="294.37,691.24 341.17,610.18"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="296.62,692.54 343.42,611.48"/>
        <lane id="D3C3_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="299.39,694.14 346.19,613.08"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="309.05,701.87 626.95,701.87"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="309.05,704.47 626.95,704.47"/>
        <lane id="D3D2_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="309.05,707.67 626.95,707.67"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="277.82,698.64 118.87,423.33"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="280.07,697.34 121.12,422.03"/>
        <lane id="D3D4_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="282.84,695.74 123.89,420.43"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="295.48,718.91 248.68,799.97"/>
        <lane id="D3E3_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="293.23,717.61 246.43,798.67"/>
        <lane id="D3E3_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="290.46,716.01 243.66,797.07"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="133.55,397.90 227.15,397.90"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="133.55,400.50 227.15,400.50"/>
        <lane id="D4C4_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="133.55,403.70 227.15,403.70"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="131.68,415.93 290.63,691.24"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="129.43,417.23 288.38,692.54"/>
        <lane id="D4D3_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="126.66,418.83 285.61,694.14"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="118.87,387.27 277.82,111.96"/>
        <lane id="D4D5_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="121.12,388.57 280.07,113.26"/>
        <lane id="D4D5_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="123.89,390.17 282.84,114.86"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="110.15,412.70 16.55,412.70"/>
        <lane id="D4E4_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="110.15,410.10 16.55,410.10"/>
        <lane id="D4E4_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="110.15,406.90 16.55,406.90"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="307.18,111.96 353.98,193.02"/>
        <lane id="D5C5_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="304.93,113.26 351.73,194.32"/>
        <lane id="D5C5_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="302.16,114.86 348.96,195.92"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="290.63,119.36 131.68,394.67"/>
        <lane id="D5D4_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="288.38,118.06 129.43,393.37"/>
        <lane id="D5D4_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="285.61,116.46 126.66,391.77"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="309.05,93.92 626.95,93.92"/>
        <lane id="D5D6_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="309.05,96.52 626.95,96.52"/>
        <lane id="D5D6_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="309.05,99.72 626.95,99.72"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="282.67,99.09 235.87,18.03"/>
        <lane id="D5E5_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="284.92,97.79 238.12,16.73"/>
        <lane id="D5E5_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="287.69,96.19 240.89,15.13"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="641.63,119.36 594.83,200.42"/>
        <lane id="D6C6_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="639.38,118.06 592.58,199.12"/>
        <lane id="D6C6_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="636.61,116.46 589.81,197.52"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="658.18,111.96 817.13,387.27"/>
        <lane id="D6D1_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="655.93,113.26 814.88,388.57"/>
        <lane id="D6D1_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="653.16,114.86 812.11,390.17"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" allow="pedestrian" speed="13.00" length="317.90" width="2.00" shape="626.95,108.72 309.05,108.72"/>
        <lane id="D6D5_1" index="1" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="626.95,106.12 309.05,106.12"/>
        <lane id="D6D5_2" index="2" disallow="pedestrian" speed="13.00" length="317.90" width="3.20" shape="626.95,102.92 309.05,102.92"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="640.52,91.69 687.32,10.63"/>
        <lane id="D6E6_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="642.77,92.99 689.57,11.93"/>
        <lane id="D6E6_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="645.54,94.59 692.34,13.53"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="919.45,412.70 825.85,412.70"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="919.45,410.10 825.85,410.10"/>
        <lane id="E1D1_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="919.45,406.90 825.85,406.90"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="934.13,423.33 716.68,799.97"/>
        <lane id="E1E2_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="931.88,422.03 714.43,798.67"/>
        <lane id="E1E2_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="929.11,420.43 711.66,797.07"/>
    </edge>
    <edge id="E1E6" from="E1" to="E6" priority="-1">
        <lane id="E1E6_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="921.32,394.67 703.87,18.03"/>
        <lane id="E1E6_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="923.57,393.37 706.12,16.73"/>
        <lane id="E1E6_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="926.34,391.77 708.89,15.13"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="687.32,799.97 640.52,718.91"/>
        <lane id="E2D2_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="689.57,798.67 642.77,717.61"/>
        <lane id="E2D2_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="692.34,797.07 645.54,716.01"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="703.87,792.57 921.32,415.93"/>
        <lane id="E2E1_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="706.12,793.87 923.57,417.23"/>
        <lane id="E2E1_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="708.89,795.47 926.34,418.83"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="685.45,818.00 250.55,818.00"/>
        <lane id="E2E3_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="685.45,815.40 250.55,815.40"/>
        <lane id="E2E3_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="685.45,812.20 250.55,812.20"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="235.87,792.57 282.67,711.51"/>
        <lane id="E3D3_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="238.12,793.87 284.92,712.81"/>
        <lane id="E3D3_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="240.89,795.47 287.69,714.41"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="250.55,803.20 685.45,803.20"/>
        <lane id="E3E2_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="250.55,805.80 685.45,805.80"/>
        <lane id="E3E2_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="250.55,809.00 685.45,809.00"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="219.32,799.97 1.87,423.33"/>
        <lane id="E3E4_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="221.57,798.67 4.12,422.03"/>
        <lane id="E3E4_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="224.34,797.07 6.89,420.43"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="16.55,397.90 110.15,397.90"/>
        <lane id="E4D4_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="16.55,400.50 110.15,400.50"/>
        <lane id="E4D4_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="16.55,403.70 110.15,403.70"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="14.68,415.93 232.13,792.57"/>
        <lane id="E4E3_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="12.43,417.23 229.88,793.87"/>
        <lane id="E4E3_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="9.66,418.83 227.11,795.47"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="1.87,387.27 219.32,10.63"/>
        <lane id="E4E5_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="4.12,388.57 221.57,11.93"/>
        <lane id="E4E5_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="6.89,390.17 224.34,13.53"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="248.68,10.63 295.48,91.69"/>
        <lane id="E5D5_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="246.43,11.93 293.23,92.99"/>
        <lane id="E5D5_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="243.66,13.53 290.46,94.59"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="232.13,18.03 14.68,394.67"/>
        <lane id="E5E4_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="229.88,16.73 12.43,393.37"/>
        <lane id="E5E4_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="227.11,15.13 9.66,391.77"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="250.55,-7.40 685.45,-7.40"/>
        <lane id="E5E6_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="250.55,-4.80 685.45,-4.80"/>
        <lane id="E5E6_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="250.55,-1.60 685.45,-1.60"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" allow="pedestrian" speed="13.00" length="93.60" width="2.00" shape="700.13,18.03 653.33,99.09"/>
        <lane id="E6D6_1" index="1" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="697.88,16.73 651.08,97.79"/>
        <lane id="E6D6_2" index="2" disallow="pedestrian" speed="13.00" length="93.60" width="3.20" shape="695.11,15.13 648.31,96.19"/>
    </edge>
    <edge id="E6E1" from="E6" to="E1" priority="-1">
        <lane id="E6E1_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="716.68,10.63 934.13,387.27"/>
        <lane id="E6E1_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="714.43,11.93 931.88,388.57"/>
        <lane id="E6E1_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="711.66,13.53 929.11,390.17"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" allow="pedestrian" speed="13.00" length="434.90" width="2.00" shape="685.45,7.40 250.55,7.40"/>
        <lane id="E6E5_1" index="1" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="685.45,4.80 250.55,4.80"/>
        <lane id="E6E5_2" index="2" disallow="pedestrian" speed="13.00" length="434.90" width="3.20" shape="685.45,1.60 250.55,1.60"/>
    </edge>

    <junction id="A1" type="unregulated" x="468.00" y="405.30" incLanes="B2A1_0 B2A1_1 B2A1_2 B1A1_0 B1A1_1 B1A1_2 B6A1_0 B6A1_1 B6A1_2 B5A1_0 B5A1_1 B5A1_2 B4A1_0 B4A1_1 B4A1_2 B3A1_0 B3A1_1 B3A1_2 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w4_0 :A1_w5_0 :A1_w0_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_8_1 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_14_1 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_20_1 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_26_1 :A1_28_0 :A1_29_0 :A1_30_0 :A1_31_0 :A1_32_0 :A1_32_1 :A1_34_0 :A1_35_0" shape="469.00,423.83 483.55,415.43 483.22,414.47 483.30,414.13 483.55,413.89 483.97,413.75 484.55,413.70 484.55,396.90 483.55,396.71 483.30,396.47 483.22,396.13 483.30,395.70 483.55,395.17 469.00,386.77 468.33,387.54 468.00,387.63 467.67,387.54 467.33,387.25 467.00,386.77 452.45,395.17 452.78,396.13 452.70,396.47 452.45,396.71 452.03,396.85 451.45,396.90 451.45,413.70 452.45,413.89 452.70,414.13 452.78,414.47 452.70,414.90 452.45,415.43 467.00,423.83 467.67,423.06 468.00,422.97 468.33,423.06 468.67,423.35"/>
    <junction id="B1" type="priority" x="585.00" y="405.30" incLanes="C1B1_0 C1B1_1 C1B1_2 B6B1_0 B6B1_1 B6B1_2 A1B1_0 A1B1_1 A1B1_2 B2B1_0 B2B1_1 B2B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_18_0 :B1_9_0 :B1_9_1 :B1_19_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="591.85,413.70 591.85,396.90 590.09,395.77 588.89,394.37 587.47,392.40 585.84,389.86 584.00,386.77 569.45,395.17 569.78,396.13 569.70,396.47 569.45,396.71 569.03,396.85 568.45,396.90 568.45,413.70 569.45,413.89 569.70,414.13 569.78,414.47 569.70,414.90 569.45,415.43 584.00,423.83 585.84,420.74 587.47,418.20 588.89,416.23 590.09,414.83 591.08,413.98">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="526.50" y="506.62" incLanes="C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A1B2_0 A1B2_1 A1B2_2 B3B2_0 B3B2_1 B3B2_2 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_1_1 :B2_17_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_18_0 :B2_9_0 :B2_9_1 :B2_19_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="522.65,516.76 537.20,508.36 537.29,506.27 537.91,504.52 538.91,502.31 540.29,499.64 542.05,496.49 527.50,488.09 526.83,488.86 526.50,488.96 526.17,488.86 525.83,488.57 525.50,488.09 510.95,496.49 511.28,497.46 511.20,497.79 510.95,498.03 510.53,498.18 509.95,498.22 509.95,515.02 513.55,515.07 516.56,515.22 518.98,515.46 520.79,515.79 522.02,516.23">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="409.50" y="506.62" incLanes="B2B3_0 B2B3_1 B2B3_2 A1B3_0 A1B3_1 A1B3_2 B4B3_0 B4B3_1 B4B3_2 C3B3_0 C3B3_1 C3B3_2 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_3_0 :B3_16_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_18_0 :B3_13_0 :B3_13_1 :B3_19_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="426.05,515.02 426.05,498.22 425.05,498.03 424.80,497.79 424.72,497.46 424.80,497.02 425.05,496.49 410.50,488.09 409.83,488.86 409.50,488.96 409.17,488.86 408.83,488.57 408.50,488.09 393.95,496.49 395.71,499.64 397.09,502.31 398.09,504.52 398.71,506.27 398.94,507.55 398.80,508.36 413.35,516.76 415.21,515.79 417.02,515.46 419.44,515.22 422.45,515.07">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="351.00" y="405.30" incLanes="B3B4_0 B3B4_1 B3B4_2 A1B4_0 A1B4_1 A1B4_2 B5B4_0 B5B4_1 B5B4_2 C4B4_0 C4B4_1 C4B4_2 :B4_w1_0 :B4_w2_0 :B4_w3_0 :B4_w0_0" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_3_0 :B4_16_0 :B4_5_0 :B4_5_1 :B4_17_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_18_0 :B4_13_0 :B4_13_1 :B4_19_0 :B4_c0_0 :B4_c1_0 :B4_c2_0 :B4_c3_0" shape="352.00,423.83 366.55,415.43 366.22,414.47 366.30,414.13 366.55,413.89 366.97,413.75 367.55,413.70 367.55,396.90 366.55,396.71 366.30,396.47 366.22,396.13 366.30,395.70 366.55,395.17 352.00,386.77 350.16,389.86 348.53,392.40 347.11,394.37 345.91,395.77 344.92,396.62 344.15,396.90 344.15,413.70 345.91,414.83 347.11,416.23 348.53,418.20 350.16,420.74">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="409.50" y="303.97" incLanes="A1B5_0 A1B5_1 A1B5_2 B6B5_0 B6B5_1 B6B5_2 C5B5_0 C5B5_1 C5B5_2 B4B5_0 B4B5_1 B4B5_2 :B5_w1_0 :B5_w2_0 :B5_w3_0 :B5_w0_0" intLanes=":B5_16_0 :B5_1_0 :B5_1_1 :B5_17_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_7_0 :B5_18_0 :B5_9_0 :B5_9_1 :B5_19_0 :B5_12_0 :B5_13_0 :B5_13_1 :B5_15_0 :B5_c0_0 :B5_c1_0 :B5_c2_0 :B5_c3_0" shape="410.50,322.51 425.05,314.11 424.72,313.14 424.80,312.81 425.05,312.57 425.47,312.42 426.05,312.37 426.05,295.57 422.45,295.53 419.44,295.38 417.02,295.14 415.21,294.81 413.98,294.37 413.35,293.84 398.80,302.24 398.71,304.33 398.09,306.07 397.09,308.29 395.71,310.96 393.95,314.11 408.50,322.51 409.17,321.74 409.50,321.64 409.83,321.74 410.17,322.03">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="526.50" y="303.97" incLanes="B1B6_0 B1B6_1 B1B6_2 C6B6_0 C6B6_1 C6B6_2 B5B6_0 B5B6_1 B5B6_2 A1B6_0 A1B6_1 A1B6_2 :B6_w1_0 :B6_w2_0 :B6_w3_0 :B6_w0_0" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_3_0 :B6_16_0 :B6_5_0 :B6_5_1 :B6_17_0 :B6_8_0 :B6_9_0 :B6_9_1 :B6_11_0 :B6_18_0 :B6_13_0 :B6_13_1 :B6_19_0 :B6_c0_0 :B6_c1_0 :B6_c2_0 :B6_c3_0" shape="527.50,322.51 542.05,314.11 540.29,310.96 538.91,308.29 537.91,306.07 537.29,304.33 537.06,303.05 537.20,302.24 522.65,293.84 520.79,294.81 518.98,295.14 516.56,295.38 513.55,295.53 509.95,295.57 509.95,312.37 510.95,312.57 511.20,312.81 511.28,313.14 511.20,313.58 510.95,314.11 525.50,322.51 526.17,321.74 526.50,321.64 526.83,321.74 527.17,322.03">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="702.00" y="405.30" incLanes="D1C1_0 D1C1_1 D1C1_2 C6C1_0 C6C1_1 C6C1_2 B1C1_0 B1C1_1 B1C1_2 C2C1_0 C2C1_1 C2C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_7_0 :C1_18_0 :C1_9_0 :C1_9_1 :C1_19_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="708.85,413.70 708.85,396.90 707.09,395.77 705.89,394.37 704.47,392.40 702.84,389.86 701.00,386.77 686.45,395.17 686.78,396.13 686.70,396.47 686.45,396.71 686.03,396.85 685.45,396.90 685.45,413.70 686.45,413.89 686.70,414.13 686.78,414.47 686.70,414.90 686.45,415.43 701.00,423.83 702.84,420.74 704.47,418.20 705.89,416.23 707.09,414.83 708.08,413.98">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="585.00" y="607.95" incLanes="D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 C3C2_0 C3C2_1 C3C2_2 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_16_0 :C2_1_0 :C2_1_1 :C2_17_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_7_0 :C2_18_0 :C2_9_0 :C2_9_1 :C2_19_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="581.15,618.08 595.70,609.68 595.79,607.59 596.41,605.85 597.41,603.64 598.79,600.96 600.55,597.82 586.00,589.42 585.33,590.19 585.00,590.28 584.67,590.19 584.33,589.90 584.00,589.42 569.45,597.82 569.78,598.78 569.70,599.12 569.45,599.36 569.03,599.50 568.45,599.55 568.45,616.35 572.05,616.40 575.06,616.54 577.48,616.78 579.29,617.12 580.52,617.55">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="351.00" y="607.95" incLanes="C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 C4C3_0 C4C3_1 C4C3_2 D3C3_0 D3C3_1 D3C3_2 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_3_0 :C3_16_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_18_0 :C3_13_0 :C3_13_1 :C3_19_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="367.55,616.35 367.55,599.55 366.55,599.36 366.30,599.12 366.22,598.78 366.30,598.35 366.55,597.82 352.00,589.42 351.33,590.19 351.00,590.28 350.67,590.19 350.33,589.90 350.00,589.42 335.45,597.82 337.21,600.96 338.59,603.64 339.59,605.85 340.21,607.59 340.44,608.87 340.30,609.68 354.85,618.08 356.71,617.12 358.52,616.78 360.94,616.54 363.95,616.40">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="234.00" y="405.30" incLanes="C3C4_0 C3C4_1 C3C4_2 B4C4_0 B4C4_1 B4C4_2 C5C4_0 C5C4_1 C5C4_2 D4C4_0 D4C4_1 D4C4_2 :C4_w1_0 :C4_w2_0 :C4_w3_0 :C4_w0_0" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_3_0 :C4_16_0 :C4_5_0 :C4_5_1 :C4_17_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_18_0 :C4_13_0 :C4_13_1 :C4_19_0 :C4_c0_0 :C4_c1_0 :C4_c2_0 :C4_c3_0" shape="235.00,423.83 249.55,415.43 249.22,414.47 249.30,414.13 249.55,413.89 249.97,413.75 250.55,413.70 250.55,396.90 249.55,396.71 249.30,396.47 249.22,396.13 249.30,395.70 249.55,395.17 235.00,386.77 233.16,389.86 231.53,392.40 230.11,394.37 228.91,395.77 227.92,396.62 227.15,396.90 227.15,413.70 228.91,414.83 230.11,416.23 231.53,418.20 233.16,420.74">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C5" type="priority" x="351.00" y="202.65" incLanes="B5C5_0 B5C5_1 B5C5_2 C6C5_0 C6C5_1 C6C5_2 D5C5_0 D5C5_1 D5C5_2 C4C5_0 C4C5_1 C4C5_2 :C5_w1_0 :C5_w2_0 :C5_w3_0 :C5_w0_0" intLanes=":C5_16_0 :C5_1_0 :C5_1_1 :C5_17_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_7_0 :C5_18_0 :C5_9_0 :C5_9_1 :C5_19_0 :C5_12_0 :C5_13_0 :C5_13_1 :C5_15_0 :C5_c0_0 :C5_c1_0 :C5_c2_0 :C5_c3_0" shape="352.00,221.18 366.55,212.78 366.22,211.82 366.30,211.48 366.55,211.24 366.97,211.10 367.55,211.05 367.55,194.25 363.95,194.20 360.94,194.06 358.52,193.82 356.71,193.48 355.48,193.05 354.85,192.52 340.30,200.92 340.21,203.01 339.59,204.75 338.59,206.96 337.21,209.64 335.45,212.78 350.00,221.18 350.67,220.41 351.00,220.32 351.33,220.41 351.67,220.70">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C6" type="priority" x="585.00" y="202.65" incLanes="C1C6_0 C1C6_1 C1C6_2 D6C6_0 D6C6_1 D6C6_2 C5C6_0 C5C6_1 C5C6_2 B6C6_0 B6C6_1 B6C6_2 :C6_w1_0 :C6_w2_0 :C6_w3_0 :C6_w0_0" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_3_0 :C6_16_0 :C6_5_0 :C6_5_1 :C6_17_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_11_0 :C6_18_0 :C6_13_0 :C6_13_1 :C6_19_0 :C6_c0_0 :C6_c1_0 :C6_c2_0 :C6_c3_0" shape="586.00,221.18 600.55,212.78 598.79,209.64 597.41,206.96 596.41,204.75 595.79,203.01 595.56,201.73 595.70,200.92 581.15,192.52 579.29,193.48 577.48,193.82 575.06,194.06 572.05,194.20 568.45,194.25 568.45,211.05 569.45,211.24 569.70,211.48 569.78,211.82 569.70,212.25 569.45,212.78 584.00,221.18 584.67,220.41 585.00,220.32 585.33,220.41 585.67,220.70">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="819.00" y="405.30" incLanes="E1D1_0 E1D1_1 E1D1_2 D6D1_0 D6D1_1 D6D1_2 C1D1_0 C1D1_1 C1D1_2 D2D1_0 D2D1_1 D2D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_16_0 :D1_1_0 :D1_1_1 :D1_17_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_7_0 :D1_18_0 :D1_9_0 :D1_9_1 :D1_19_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="825.85,413.70 825.85,396.90 824.09,395.77 822.89,394.37 821.47,392.40 819.84,389.86 818.00,386.77 803.45,395.17 803.78,396.13 803.70,396.47 803.45,396.71 803.03,396.85 802.45,396.90 802.45,413.70 803.45,413.89 803.70,414.13 803.78,414.47 803.70,414.90 803.45,415.43 818.00,423.83 819.84,420.74 821.47,418.20 822.89,416.23 824.09,414.83 825.08,413.98">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="643.50" y="709.27" incLanes="E2D2_0 E2D2_1 E2D2_2 D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2 D3D2_0 D3D2_1 D3D2_2 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_16_0 :D2_1_0 :D2_1_1 :D2_17_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_7_0 :D2_18_0 :D2_9_0 :D2_9_1 :D2_19_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="639.65,719.41 654.20,711.01 654.29,708.92 654.91,707.17 655.91,704.96 657.29,702.29 659.05,699.14 644.50,690.74 643.83,691.51 643.50,691.61 643.17,691.51 642.83,691.22 642.50,690.74 627.95,699.14 628.28,700.11 628.20,700.44 627.95,700.68 627.53,700.83 626.95,700.87 626.95,717.67 630.55,717.72 633.56,717.87 635.98,718.11 637.79,718.44 639.02,718.88">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="292.50" y="709.27" incLanes="D2D3_0 D2D3_1 D2D3_2 C3D3_0 C3D3_1 C3D3_2 D4D3_0 D4D3_1 D4D3_2 E3D3_0 E3D3_1 E3D3_2 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_3_0 :D3_16_0 :D3_5_0 :D3_5_1 :D3_17_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_18_0 :D3_13_0 :D3_13_1 :D3_19_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="309.05,717.67 309.05,700.87 308.05,700.68 307.80,700.44 307.72,700.11 307.80,699.67 308.05,699.14 293.50,690.74 292.83,691.51 292.50,691.61 292.17,691.51 291.83,691.22 291.50,690.74 276.95,699.14 278.71,702.29 280.09,704.96 281.09,707.17 281.71,708.92 281.94,710.20 281.80,711.01 296.35,719.41 298.21,718.44 300.02,718.11 302.44,717.87 305.45,717.72">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="117.00" y="405.30" incLanes="D3D4_0 D3D4_1 D3D4_2 C4D4_0 C4D4_1 C4D4_2 D5D4_0 D5D4_1 D5D4_2 E4D4_0 E4D4_1 E4D4_2 :D4_w1_0 :D4_w2_0 :D4_w3_0 :D4_w0_0" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_3_0 :D4_16_0 :D4_5_0 :D4_5_1 :D4_17_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_18_0 :D4_13_0 :D4_13_1 :D4_19_0 :D4_c0_0 :D4_c1_0 :D4_c2_0 :D4_c3_0" shape="118.00,423.83 132.55,415.43 132.22,414.47 132.30,414.13 132.55,413.89 132.97,413.75 133.55,413.70 133.55,396.90 132.55,396.71 132.30,396.47 132.22,396.13 132.30,395.70 132.55,395.17 118.00,386.77 116.16,389.86 114.53,392.40 113.11,394.37 111.91,395.77 110.92,396.62 110.15,396.90 110.15,413.70 111.91,414.83 113.11,416.23 114.53,418.20 116.16,420.74">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D5" type="priority" x="292.50" y="101.32" incLanes="C5D5_0 C5D5_1 C5D5_2 D6D5_0 D6D5_1 D6D5_2 E5D5_0 E5D5_1 E5D5_2 D4D5_0 D4D5_1 D4D5_2 :D5_w1_0 :D5_w2_0 :D5_w3_0 :D5_w0_0" intLanes=":D5_16_0 :D5_1_0 :D5_1_1 :D5_17_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_7_0 :D5_18_0 :D5_9_0 :D5_9_1 :D5_19_0 :D5_12_0 :D5_13_0 :D5_13_1 :D5_15_0 :D5_c0_0 :D5_c1_0 :D5_c2_0 :D5_c3_0" shape="293.50,119.86 308.05,111.46 307.72,110.49 307.80,110.16 308.05,109.92 308.47,109.77 309.05,109.72 309.05,92.92 305.45,92.88 302.44,92.73 300.02,92.49 298.21,92.16 296.98,91.72 296.35,91.19 281.80,99.59 281.71,101.68 281.09,103.42 280.09,105.64 278.71,108.31 276.95,111.46 291.50,119.86 292.17,119.09 292.50,118.99 292.83,119.09 293.17,119.38">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D6" type="priority" x="643.50" y="101.32" incLanes="D1D6_0 D1D6_1 D1D6_2 E6D6_0 E6D6_1 E6D6_2 D5D6_0 D5D6_1 D5D6_2 C6D6_0 C6D6_1 C6D6_2 :D6_w1_0 :D6_w2_0 :D6_w3_0 :D6_w0_0" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_3_0 :D6_16_0 :D6_5_0 :D6_5_1 :D6_17_0 :D6_8_0 :D6_9_0 :D6_9_1 :D6_11_0 :D6_18_0 :D6_13_0 :D6_13_1 :D6_19_0 :D6_c0_0 :D6_c1_0 :D6_c2_0 :D6_c3_0" shape="644.50,119.86 659.05,111.46 657.29,108.31 655.91,105.64 654.91,103.42 654.29,101.68 654.06,100.40 654.20,99.59 639.65,91.19 637.79,92.16 635.98,92.49 633.56,92.73 630.55,92.88 626.95,92.92 626.95,109.72 627.95,109.92 628.20,110.16 628.28,110.49 628.20,110.93 627.95,111.46 642.50,119.86 643.17,119.09 643.50,118.99 643.83,119.09 644.17,119.38">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E1" type="priority" x="936.00" y="405.30" incLanes="E6E1_0 E6E1_1 E6E1_2 D1E1_0 D1E1_1 D1E1_2 E2E1_0 E2E1_1 E2E1_2 :E1_w1_0 :E1_w2_0 :E1_w0_0" intLanes=":E1_0_0 :E1_0_1 :E1_8_0 :E1_3_0 :E1_4_0 :E1_9_0 :E1_10_0 :E1_11_0 :E1_c0_0 :E1_c1_0 :E1_c2_0" shape="935.00,386.77 920.45,395.17 920.78,396.13 920.70,396.47 920.45,396.71 920.03,396.85 919.45,396.90 919.45,413.70 920.45,413.89 920.70,414.13 920.78,414.47 920.70,414.90 920.45,415.43 935.00,423.83 937.97,417.65 939.76,411.48 940.35,405.30 939.76,399.12 937.97,392.95">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="702.00" y="810.60" incLanes="E1E2_0 E1E2_1 E1E2_2 D2E2_0 D2E2_1 D2E2_2 E3E2_0 E3E2_1 E3E2_2 :E2_w1_0 :E2_w2_0 :E2_w0_0" intLanes=":E2_0_0 :E2_0_1 :E2_8_0 :E2_3_0 :E2_4_0 :E2_9_0 :E2_10_0 :E2_11_0 :E2_c0_0 :E2_c1_0 :E2_c2_0" shape="717.55,800.47 703.00,792.07 702.33,792.84 702.00,792.93 701.67,792.84 701.33,792.55 701.00,792.07 686.45,800.47 686.78,801.43 686.70,801.77 686.45,802.01 686.03,802.15 685.45,802.20 685.45,819.00 692.29,818.48 698.53,816.94 704.17,814.37 709.23,810.76 713.69,806.13">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="234.00" y="810.60" incLanes="E2E3_0 E2E3_1 E2E3_2 D3E3_0 D3E3_1 D3E3_2 E4E3_0 E4E3_1 E4E3_2 :E3_w1_0 :E3_w2_0 :E3_w0_0" intLanes=":E3_0_0 :E3_0_1 :E3_8_0 :E3_3_0 :E3_4_0 :E3_9_0 :E3_10_0 :E3_11_0 :E3_c0_0 :E3_c1_0 :E3_c2_0" shape="250.55,819.00 250.55,802.20 249.55,802.01 249.30,801.77 249.22,801.43 249.30,801.00 249.55,800.47 235.00,792.07 234.33,792.84 234.00,792.93 233.67,792.84 233.33,792.55 233.00,792.07 218.45,800.47 222.31,806.13 226.77,810.76 231.83,814.37 237.47,816.94 243.71,818.48">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="0.00" y="405.30" incLanes="E3E4_0 E3E4_1 E3E4_2 D4E4_0 D4E4_1 D4E4_2 E5E4_0 E5E4_1 E5E4_2 :E4_w1_0 :E4_w2_0 :E4_w0_0" intLanes=":E4_0_0 :E4_0_1 :E4_8_0 :E4_3_0 :E4_4_0 :E4_9_0 :E4_10_0 :E4_11_0 :E4_c0_0 :E4_c1_0 :E4_c2_0" shape="1.00,423.83 15.55,415.43 15.22,414.47 15.30,414.13 15.55,413.89 15.97,413.75 16.55,413.70 16.55,396.90 15.55,396.71 15.30,396.47 15.22,396.13 15.30,395.70 15.55,395.17 1.00,386.77 -1.97,392.95 -3.76,399.12 -4.35,405.30 -3.76,411.48 -1.97,417.65">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="1"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="E5" type="priority" x="234.00" y="0.00" incLanes="D5E5_0 D5E5_1 D5E5_2 E6E5_0 E6E5_1 E6E5_2 E4E5_0 E4E5_1 E4E5_2 :E5_w1_0 :E5_w2_0 :E5_w0_0" intLanes=":E5_0_0 :E5_1_0 :E5_8_0 :E5_9_0 :E5_10_0 :E5_5_0 :E5_5_1 :E5_11_0 :E5_c0_0 :E5_c1_0 :E5_c2_0" shape="235.00,18.53 249.55,10.13 249.22,9.17 249.30,8.83 249.55,8.59 249.97,8.45 250.55,8.40 250.55,-8.40 243.71,-7.89 237.47,-6.34 231.83,-3.77 226.77,-0.16 222.31,4.47 218.45,10.13 233.00,18.53 233.67,17.76 234.00,17.67 234.33,17.76 234.67,18.05">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="1"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="1"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011000" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="E6" type="priority" x="702.00" y="0.00" incLanes="E1E6_0 E1E6_1 E1E6_2 E5E6_0 E5E6_1 E5E6_2 D6E6_0 D6E6_1 D6E6_2 :E6_w1_0 :E6_w2_0 :E6_w0_0" intLanes=":E6_8_0 :E6_9_0 :E6_10_0 :E6_3_0 :E6_3_1 :E6_11_0 :E6_6_0 :E6_7_0 :E6_c0_0 :E6_c1_0 :E6_c2_0" shape="703.00,18.53 717.55,10.13 713.69,4.47 709.23,-0.16 704.17,-3.77 698.53,-6.34 692.29,-7.89 685.45,-8.40 685.45,8.40 686.45,8.59 686.70,8.83 686.78,9.17 686.70,9.60 686.45,10.13 701.00,18.53 701.67,17.76 702.00,17.67 702.33,17.76 702.67,18.05">
        <request index="0"  response="10000000000" foes="10100000000" cont="1"/>
        <request index="1"  response="00000000000" foes="01111100000" cont="1"/>
        <request index="2"  response="00000000000" foes="01111100000" cont="1"/>
        <request index="3"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="5"  response="10000000110" foes="11010000110" cont="1"/>
        <request index="6"  response="01000000110" foes="11000000110" cont="0"/>
        <request index="7"  response="00100111110" foes="10100111110" cont="0"/>
        <request index="8"  response="00000011111" foes="00010011111" cont="0"/>
        <request index="9"  response="00000111110" foes="00001111110" cont="0"/>
        <request index="10" response="00011000000" foes="00011100001" cont="0"/>
    </junction>

    <junction id=":B1_16_0" type="internal" x="583.01" y="418.64" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="588.83" y="406.18" incLanes=":B1_3_0 A1B1_1 A1B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="573.76" y="397.30" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_19_0" type="internal" x="573.76" y="404.41" incLanes=":B1_11_0 C1B1_1 C1B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="513.95" y="511.57" incLanes=":B2_0_0" intLanes=":B2_5_0 :B2_5_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="527.65" y="510.38" incLanes=":B2_3_0 A1B2_1 A1B2_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="527.81" y="492.89" incLanes=":B2_8_0" intLanes=":B2_3_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_19_0" type="internal" x="521.65" y="496.45" incLanes=":B2_11_0 C2B2_1 C2B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B3_16_0" type="internal" x="422.05" y="500.89" incLanes=":B3_4_0" intLanes=":B3_9_0 :B3_9_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_17_0" type="internal" x="415.89" y="497.34" incLanes=":B3_7_0 C3B3_1 C3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_18_0" type="internal" x="398.94" y="498.23" incLanes=":B3_12_0" intLanes=":B3_1_0 :B3_1_1 :B3_7_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_19_0" type="internal" x="406.83" y="509.50" incLanes=":B3_15_0 A1B3_1 A1B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_16_0" type="internal" x="362.24" y="413.30" incLanes=":B4_4_0" intLanes=":B4_9_0 :B4_9_1 :B4_15_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_17_0" type="internal" x="362.24" y="406.19" incLanes=":B4_7_0 C4B4_1 C4B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_18_0" type="internal" x="352.99" y="391.96" incLanes=":B4_12_0" intLanes=":B4_1_0 :B4_1_1 :B4_7_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_19_0" type="internal" x="347.17" y="404.42" incLanes=":B4_15_0 A1B4_1 A1B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_9_1 :B4_11_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B5_16_0" type="internal" x="408.19" y="317.71" incLanes=":B5_0_0" intLanes=":B5_5_0 :B5_5_1 :B5_11_0 :B5_c0_0 :B5_c3_0"/>
    <junction id=":B5_17_0" type="internal" x="414.35" y="314.15" incLanes=":B5_3_0 C5B5_1 C5B5_2" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_13_0 :B5_13_1 :B5_15_0 :B5_c0_0 :B5_c1_0"/>
    <junction id=":B5_18_0" type="internal" x="422.05" y="299.03" incLanes=":B5_8_0" intLanes=":B5_3_0 :B5_13_0 :B5_13_1 :B5_c1_0 :B5_c2_0"/>
    <junction id=":B5_19_0" type="internal" x="408.35" y="300.22" incLanes=":B5_11_0 A1B5_1 A1B5_2" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_5_0 :B5_5_1 :B5_7_0 :B5_13_0 :B5_13_1 :B5_15_0 :B5_c2_0 :B5_c3_0"/>
    <junction id=":B6_16_0" type="internal" x="537.06" y="312.37" incLanes=":B6_4_0" intLanes=":B6_9_0 :B6_9_1 :B6_15_0 :B6_c0_0 :B6_c1_0"/>
    <junction id=":B6_17_0" type="internal" x="529.17" y="301.10" incLanes=":B6_7_0 A1B6_1 A1B6_2" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_9_0 :B6_9_1 :B6_11_0 :B6_12_0 :B6_13_0 :B6_13_1 :B6_c1_0 :B6_c2_0"/>
    <junction id=":B6_18_0" type="internal" x="513.95" y="309.71" incLanes=":B6_12_0" intLanes=":B6_1_0 :B6_1_1 :B6_7_0 :B6_c2_0 :B6_c3_0"/>
    <junction id=":B6_19_0" type="internal" x="520.11" y="313.26" incLanes=":B6_15_0 C6B6_1 C6B6_2" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_4_0 :B6_5_0 :B6_5_1 :B6_9_0 :B6_9_1 :B6_11_0 :B6_c0_0 :B6_c3_0"/>
    <junction id=":C1_16_0" type="internal" x="700.01" y="418.64" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="705.83" y="406.18" incLanes=":C1_3_0 B1C1_1 B1C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="690.76" y="397.30" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_19_0" type="internal" x="690.76" y="404.41" incLanes=":C1_11_0 D1C1_1 D1C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="572.45" y="612.89" incLanes=":C2_0_0" intLanes=":C2_5_0 :C2_5_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_17_0" type="internal" x="586.15" y="611.70" incLanes=":C2_3_0 B2C2_1 B2C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_18_0" type="internal" x="586.31" y="594.22" incLanes=":C2_8_0" intLanes=":C2_3_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_19_0" type="internal" x="580.15" y="597.77" incLanes=":C2_11_0 D2C2_1 D2C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C3_16_0" type="internal" x="363.55" y="602.22" incLanes=":C3_4_0" intLanes=":C3_9_0 :C3_9_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_17_0" type="internal" x="357.39" y="598.67" incLanes=":C3_7_0 D3C3_1 D3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_18_0" type="internal" x="340.44" y="599.55" incLanes=":C3_12_0" intLanes=":C3_1_0 :C3_1_1 :C3_7_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_19_0" type="internal" x="348.33" y="610.82" incLanes=":C3_15_0 B3C3_1 B3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_16_0" type="internal" x="245.24" y="413.30" incLanes=":C4_4_0" intLanes=":C4_9_0 :C4_9_1 :C4_15_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_17_0" type="internal" x="245.24" y="406.19" incLanes=":C4_7_0 D4C4_1 D4C4_2" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_18_0" type="internal" x="235.99" y="391.96" incLanes=":C4_12_0" intLanes=":C4_1_0 :C4_1_1 :C4_7_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_19_0" type="internal" x="230.17" y="404.42" incLanes=":C4_15_0 B4C4_1 B4C4_2" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_9_1 :C4_11_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C5_16_0" type="internal" x="349.69" y="216.38" incLanes=":C5_0_0" intLanes=":C5_5_0 :C5_5_1 :C5_11_0 :C5_c0_0 :C5_c3_0"/>
    <junction id=":C5_17_0" type="internal" x="355.85" y="212.83" incLanes=":C5_3_0 D5C5_1 D5C5_2" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_13_0 :C5_13_1 :C5_15_0 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_18_0" type="internal" x="363.55" y="197.71" incLanes=":C5_8_0" intLanes=":C5_3_0 :C5_13_0 :C5_13_1 :C5_c1_0 :C5_c2_0"/>
    <junction id=":C5_19_0" type="internal" x="349.85" y="198.90" incLanes=":C5_11_0 B5C5_1 B5C5_2" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_5_0 :C5_5_1 :C5_7_0 :C5_13_0 :C5_13_1 :C5_15_0 :C5_c2_0 :C5_c3_0"/>
    <junction id=":C6_16_0" type="internal" x="595.56" y="211.05" incLanes=":C6_4_0" intLanes=":C6_9_0 :C6_9_1 :C6_15_0 :C6_c0_0 :C6_c1_0"/>
    <junction id=":C6_17_0" type="internal" x="587.67" y="199.77" incLanes=":C6_7_0 B6C6_1 B6C6_2" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_9_0 :C6_9_1 :C6_11_0 :C6_12_0 :C6_13_0 :C6_13_1 :C6_c1_0 :C6_c2_0"/>
    <junction id=":C6_18_0" type="internal" x="572.45" y="208.38" incLanes=":C6_12_0" intLanes=":C6_1_0 :C6_1_1 :C6_7_0 :C6_c2_0 :C6_c3_0"/>
    <junction id=":C6_19_0" type="internal" x="578.61" y="211.93" incLanes=":C6_15_0 D6C6_1 D6C6_2" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_9_0 :C6_9_1 :C6_11_0 :C6_c0_0 :C6_c3_0"/>
    <junction id=":D1_16_0" type="internal" x="817.01" y="418.64" incLanes=":D1_0_0" intLanes=":D1_5_0 :D1_5_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_17_0" type="internal" x="822.83" y="406.18" incLanes=":D1_3_0 C1D1_1 C1D1_2" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_18_0" type="internal" x="807.76" y="397.30" incLanes=":D1_8_0" intLanes=":D1_3_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_19_0" type="internal" x="807.76" y="404.41" incLanes=":D1_11_0 E1D1_1 E1D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D2_16_0" type="internal" x="630.95" y="714.22" incLanes=":D2_0_0" intLanes=":D2_5_0 :D2_5_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_17_0" type="internal" x="644.65" y="713.02" incLanes=":D2_3_0 C2D2_1 C2D2_2" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_18_0" type="internal" x="644.81" y="695.54" incLanes=":D2_8_0" intLanes=":D2_3_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_19_0" type="internal" x="638.65" y="699.10" incLanes=":D2_11_0 E2D2_1 E2D2_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D3_16_0" type="internal" x="305.05" y="703.54" incLanes=":D3_4_0" intLanes=":D3_9_0 :D3_9_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_17_0" type="internal" x="298.89" y="699.99" incLanes=":D3_7_0 E3D3_1 E3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_18_0" type="internal" x="281.94" y="700.88" incLanes=":D3_12_0" intLanes=":D3_1_0 :D3_1_1 :D3_7_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_19_0" type="internal" x="289.83" y="712.15" incLanes=":D3_15_0 C3D3_1 C3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D4_16_0" type="internal" x="128.24" y="413.30" incLanes=":D4_4_0" intLanes=":D4_9_0 :D4_9_1 :D4_15_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_17_0" type="internal" x="128.24" y="406.19" incLanes=":D4_7_0 E4D4_1 E4D4_2" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_18_0" type="internal" x="118.99" y="391.96" incLanes=":D4_12_0" intLanes=":D4_1_0 :D4_1_1 :D4_7_0 :D4_c2_0 :D4_c3_0"/>
    <junction id=":D4_19_0" type="internal" x="113.17" y="404.42" incLanes=":D4_15_0 C4D4_1 C4D4_2" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0 :D4_c0_0 :D4_c3_0"/>
    <junction id=":D5_16_0" type="internal" x="291.19" y="115.06" incLanes=":D5_0_0" intLanes=":D5_5_0 :D5_5_1 :D5_11_0 :D5_c0_0 :D5_c3_0"/>
    <junction id=":D5_17_0" type="internal" x="297.35" y="111.50" incLanes=":D5_3_0 E5D5_1 E5D5_2" intLanes=":D5_5_0 :D5_5_1 :D5_7_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_13_0 :D5_13_1 :D5_15_0 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_18_0" type="internal" x="305.05" y="96.38" incLanes=":D5_8_0" intLanes=":D5_3_0 :D5_13_0 :D5_13_1 :D5_c1_0 :D5_c2_0"/>
    <junction id=":D5_19_0" type="internal" x="291.35" y="97.57" incLanes=":D5_11_0 C5D5_1 C5D5_2" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_5_0 :D5_5_1 :D5_7_0 :D5_13_0 :D5_13_1 :D5_15_0 :D5_c2_0 :D5_c3_0"/>
    <junction id=":D6_16_0" type="internal" x="654.06" y="109.72" incLanes=":D6_4_0" intLanes=":D6_9_0 :D6_9_1 :D6_15_0 :D6_c0_0 :D6_c1_0"/>
    <junction id=":D6_17_0" type="internal" x="646.17" y="98.45" incLanes=":D6_7_0 C6D6_1 C6D6_2" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_9_0 :D6_9_1 :D6_11_0 :D6_12_0 :D6_13_0 :D6_13_1 :D6_c1_0 :D6_c2_0"/>
    <junction id=":D6_18_0" type="internal" x="630.95" y="107.06" incLanes=":D6_12_0" intLanes=":D6_1_0 :D6_1_1 :D6_7_0 :D6_c2_0 :D6_c3_0"/>
    <junction id=":D6_19_0" type="internal" x="637.11" y="110.61" incLanes=":D6_15_0 E6D6_1 E6D6_2" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_9_0 :D6_9_1 :D6_11_0 :D6_c0_0 :D6_c3_0"/>
    <junction id=":E1_8_0" type="internal" x="931.95" y="399.01" incLanes=":E1_2_0 E2E1_1 E2E1_2" intLanes=":E1_4_0 :E1_6_0 :E1_6_1 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_9_0" type="internal" x="923.45" y="411.03" incLanes=":E1_5_0" intLanes=":E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_10_0" type="internal" x="925.17" y="397.06" incLanes=":E1_6_0" intLanes=":E1_2_0 :E1_3_0 :E1_4_0 :E1_c0_0 :E1_c2_0"/>
    <junction id=":E1_11_0" type="internal" x="927.94" y="395.46" incLanes=":E1_6_1" intLanes=":E1_2_0 :E1_3_0 :E1_4_0 :E1_c0_0 :E1_c2_0"/>
    <junction id=":E2_8_0" type="internal" x="705.42" y="803.95" incLanes=":E2_2_0 E3E2_1 E3E2_2" intLanes=":E2_4_0 :E2_6_0 :E2_6_1 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_9_0" type="internal" x="690.76" y="802.60" incLanes=":E2_5_0" intLanes=":E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_10_0" type="internal" x="703.72" y="797.10" incLanes=":E2_6_0" intLanes=":E2_2_0 :E2_3_0 :E2_4_0 :E2_c0_0 :E2_c2_0"/>
    <junction id=":E2_11_0" type="internal" x="706.49" y="798.70" incLanes=":E2_6_1" intLanes=":E2_2_0 :E2_3_0 :E2_4_0 :E2_c0_0 :E2_c2_0"/>
    <junction id=":E3_8_0" type="internal" x="241.47" y="810.24" incLanes=":E3_2_0 E4E3_1 E4E3_2" intLanes=":E3_4_0 :E3_6_0 :E3_6_1 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_9_0" type="internal" x="235.31" y="796.87" incLanes=":E3_5_0" intLanes=":E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_10_0" type="internal" x="246.55" y="805.34" incLanes=":E3_6_0" intLanes=":E3_2_0 :E3_3_0 :E3_4_0 :E3_c0_0 :E3_c2_0"/>
    <junction id=":E3_11_0" type="internal" x="246.55" y="808.54" incLanes=":E3_6_1" intLanes=":E3_2_0 :E3_3_0 :E3_4_0 :E3_c0_0 :E3_c2_0"/>
    <junction id=":E4_8_0" type="internal" x="4.05" y="411.59" incLanes=":E4_2_0 E5E4_1 E5E4_2" intLanes=":E4_4_0 :E4_6_0 :E4_6_1 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_9_0" type="internal" x="12.55" y="399.57" incLanes=":E4_5_0" intLanes=":E4_c1_0 :E4_c2_0"/>
    <junction id=":E4_10_0" type="internal" x="10.83" y="413.54" incLanes=":E4_6_0" intLanes=":E4_2_0 :E4_3_0 :E4_4_0 :E4_c0_0 :E4_c2_0"/>
    <junction id=":E4_11_0" type="internal" x="8.06" y="415.14" incLanes=":E4_6_1" intLanes=":E4_2_0 :E4_3_0 :E4_4_0 :E4_c0_0 :E4_c2_0"/>
    <junction id=":E5_8_0" type="internal" x="245.24" y="8.00" incLanes=":E5_2_0" intLanes=":E5_c0_0 :E5_c1_0"/>
    <junction id=":E5_9_0" type="internal" x="232.28" y="13.50" incLanes=":E5_3_0" intLanes=":E5_0_0 :E5_1_0 :E5_7_0 :E5_c1_0 :E5_c2_0"/>
    <junction id=":E5_10_0" type="internal" x="229.51" y="11.90" incLanes=":E5_3_1" intLanes=":E5_0_0 :E5_1_0 :E5_7_0 :E5_c1_0 :E5_c2_0"/>
    <junction id=":E5_11_0" type="internal" x="230.58" y="6.65" incLanes=":E5_7_0 E6E5_1 E6E5_2" intLanes=":E5_1_0 :E5_3_0 :E5_3_1 :E5_c0_0 :E5_c2_0"/>
    <junction id=":E6_8_0" type="internal" x="700.69" y="13.73" incLanes=":E6_0_0" intLanes=":E6_c0_0 :E6_c2_0"/>
    <junction id=":E6_9_0" type="internal" x="689.45" y="5.26" incLanes=":E6_1_0" intLanes=":E6_5_0 :E6_6_0 :E6_7_0 :E6_c0_0 :E6_c1_0"/>
    <junction id=":E6_10_0" type="internal" x="689.45" y="2.06" incLanes=":E6_1_1" intLanes=":E6_5_0 :E6_6_0 :E6_7_0 :E6_c0_0 :E6_c1_0"/>
    <junction id=":E6_11_0" type="internal" x="694.53" y="0.36" incLanes=":E6_5_0 E1E6_1 E1E6_2" intLanes=":E6_1_0 :E6_1_1 :E6_7_0 :E6_c1_0 :E6_c2_0"/>

    <connection from="A1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_8_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_9_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_9_1" dir="s" state="M"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_11_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_9_0" dir="s" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="2" toLane="2" via=":B2_9_1" dir="s" state="M"/>
    <connection from="A1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_11_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_4_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_0" dir="s" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="2" toLane="2" via=":B3_5_1" dir="s" state="M"/>
    <connection from="A1B3" to="B3B4" fromLane="2" toLane="2" via=":B3_7_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_4_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_5_0" dir="s" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="2" toLane="2" via=":B4_5_1" dir="s" state="M"/>
    <connection from="A1B4" to="B4B5" fromLane="2" toLane="2" via=":B4_7_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="1" toLane="1" via=":B5_0_0" dir="r" state="m"/>
    <connection from="A1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_1_0" dir="s" state="M"/>
    <connection from="A1B5" to="B5C5" fromLane="2" toLane="2" via=":B5_1_1" dir="s" state="M"/>
    <connection from="A1B5" to="B5B6" fromLane="2" toLane="2" via=":B5_3_0" dir="l" state="m"/>
    <connection from="A1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_12_0" dir="r" state="m"/>
    <connection from="A1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_13_0" dir="s" state="M"/>
    <connection from="A1B6" to="B6C6" fromLane="2" toLane="2" via=":B6_13_1" dir="s" state="M"/>
    <connection from="A1B6" to="B6B1" fromLane="2" toLane="2" via=":B6_15_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="1" toLane="1" via=":A1_6_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_7_0" dir="R" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_8_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="2" toLane="2" via=":A1_8_1" dir="s" state="M"/>
    <connection from="B1A1" to="A1B5" fromLane="2" toLane="2" via=":A1_10_0" dir="L" state="M"/>
    <connection from="B1A1" to="A1B6" fromLane="2" toLane="2" via=":A1_11_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_4_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" dir="L" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_5_1" dir="L" state="m"/>
    <connection from="B1B2" to="B2A1" fromLane="2" toLane="2" via=":B2_7_0" dir="l" state="m"/>
    <connection from="B1B6" to="B6A1" fromLane="1" toLane="1" via=":B6_0_0" dir="r" state="m"/>
    <connection from="B1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_0" dir="R" state="m"/>
    <connection from="B1B6" to="B6B5" fromLane="2" toLane="2" via=":B6_1_1" dir="R" state="m"/>
    <connection from="B1B6" to="B6C6" fromLane="2" toLane="2" via=":B6_3_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_8_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_9_0" dir="s" state="M"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_9_1" dir="s" state="M"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_11_0" dir="l" state="m"/>
    <connection from="B2A1" to="A1B3" fromLane="1" toLane="1" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_2_0" dir="s" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="2" toLane="2" via=":A1_2_1" dir="s" state="M"/>
    <connection from="B2A1" to="A1B6" fromLane="2" toLane="2" via=":A1_4_0" dir="L" state="M"/>
    <connection from="B2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_5_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1B6" fromLane="1" toLane="1" via=":B1_13_0" dir="R" state="m"/>
    <connection from="B2B1" to="B1B6" fromLane="2" toLane="2" via=":B1_13_1" dir="R" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_15_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_0_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" dir="L" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="2" toLane="2" via=":B3_1_1" dir="L" state="m"/>
    <connection from="B2B3" to="B3A1" fromLane="2" toLane="2" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_9_1" dir="s" state="M"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_11_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="1" toLane="1" via=":A1_30_0" dir="r" state="M"/>
    <connection from="B3A1" to="A1B5" fromLane="1" toLane="1" via=":A1_31_0" dir="R" state="M"/>
    <connection from="B3A1" to="A1B6" fromLane="1" toLane="1" via=":A1_32_0" dir="s" state="M"/>
    <connection from="B3A1" to="A1B6" fromLane="2" toLane="2" via=":A1_32_1" dir="s" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="2" toLane="2" via=":A1_34_0" dir="L" state="M"/>
    <connection from="B3A1" to="A1B2" fromLane="2" toLane="2" via=":A1_35_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A1" fromLane="1" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_13_0" dir="R" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="2" toLane="2" via=":B2_13_1" dir="R" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_15_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_0_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_0" dir="L" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="2" toLane="2" via=":B4_1_1" dir="L" state="m"/>
    <connection from="B3B4" to="B4A1" fromLane="2" toLane="2" via=":B4_3_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_4_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_5_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="2" toLane="2" via=":C3_5_1" dir="s" state="M"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="2" via=":C3_7_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="1" toLane="1" via=":A1_24_0" dir="r" state="M"/>
    <connection from="B4A1" to="A1B6" fromLane="1" toLane="1" via=":A1_25_0" dir="R" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_26_0" dir="s" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="2" toLane="2" via=":A1_26_1" dir="s" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="2" toLane="2" via=":A1_28_0" dir="L" state="M"/>
    <connection from="B4A1" to="A1B3" fromLane="2" toLane="2" via=":A1_29_0" dir="l" state="M"/>
    <connection from="B4B3" to="B3A1" fromLane="1" toLane="1" via=":B3_8_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_9_0" dir="R" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="2" toLane="2" via=":B3_9_1" dir="R" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="2" toLane="2" via=":B3_11_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="1" via=":B5_12_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_13_0" dir="L" state="m"/>
    <connection from="B4B5" to="B5B6" fromLane="2" toLane="2" via=":B5_13_1" dir="L" state="m"/>
    <connection from="B4B5" to="B5A1" fromLane="2" toLane="2" via=":B5_15_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_4_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_5_0" dir="s" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="2" toLane="2" via=":C4_5_1" dir="s" state="M"/>
    <connection from="B4C4" to="C4C5" fromLane="2" toLane="2" via=":C4_7_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B6" fromLane="1" toLane="1" via=":A1_18_0" dir="r" state="M"/>
    <connection from="B5A1" to="A1B1" fromLane="1" toLane="1" via=":A1_19_0" dir="R" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="1" via=":A1_20_0" dir="s" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="2" toLane="2" via=":A1_20_1" dir="s" state="M"/>
    <connection from="B5A1" to="A1B3" fromLane="2" toLane="2" via=":A1_22_0" dir="L" state="M"/>
    <connection from="B5A1" to="A1B4" fromLane="2" toLane="2" via=":A1_23_0" dir="l" state="M"/>
    <connection from="B5B4" to="B4A1" fromLane="1" toLane="1" via=":B4_8_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_9_0" dir="R" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="2" toLane="2" via=":B4_9_1" dir="R" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="2" toLane="2" via=":B4_11_0" dir="l" state="m"/>
    <connection from="B5B6" to="B6C6" fromLane="1" toLane="1" via=":B6_8_0" dir="r" state="m"/>
    <connection from="B5B6" to="B6B1" fromLane="1" toLane="1" via=":B6_9_0" dir="L" state="m"/>
    <connection from="B5B6" to="B6B1" fromLane="2" toLane="2" via=":B6_9_1" dir="L" state="m"/>
    <connection from="B5B6" to="B6A1" fromLane="2" toLane="2" via=":B6_11_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_0_0" dir="r" state="m"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_1_0" dir="s" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="2" toLane="2" via=":C5_1_1" dir="s" state="M"/>
    <connection from="B5C5" to="C5C6" fromLane="2" toLane="2" via=":C5_3_0" dir="l" state="m"/>
    <connection from="B6A1" to="A1B1" fromLane="1" toLane="1" via=":A1_12_0" dir="r" state="M"/>
    <connection from="B6A1" to="A1B2" fromLane="1" toLane="1" via=":A1_13_0" dir="R" state="M"/>
    <connection from="B6A1" to="A1B3" fromLane="1" toLane="1" via=":A1_14_0" dir="s" state="M"/>
    <connection from="B6A1" to="A1B3" fromLane="2" toLane="2" via=":A1_14_1" dir="s" state="M"/>
    <connection from="B6A1" to="A1B4" fromLane="2" toLane="2" via=":A1_16_0" dir="L" state="M"/>
    <connection from="B6A1" to="A1B5" fromLane="2" toLane="2" via=":A1_17_0" dir="l" state="M"/>
    <connection from="B6B1" to="B1C1" fromLane="1" toLane="1" via=":B1_4_0" dir="r" state="m"/>
    <connection from="B6B1" to="B1B2" fromLane="1" toLane="1" via=":B1_5_0" dir="L" state="m"/>
    <connection from="B6B1" to="B1B2" fromLane="2" toLane="2" via=":B1_5_1" dir="L" state="m"/>
    <connection from="B6B1" to="B1A1" fromLane="2" toLane="2" via=":B1_7_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5A1" fromLane="1" toLane="1" via=":B5_4_0" dir="r" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_5_0" dir="R" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="2" toLane="2" via=":B5_5_1" dir="R" state="m"/>
    <connection from="B6B5" to="B5C5" fromLane="2" toLane="2" via=":B5_7_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_12_0" dir="r" state="m"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_13_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6D6" fromLane="2" toLane="2" via=":C6_13_1" dir="s" state="M"/>
    <connection from="B6C6" to="C6C1" fromLane="2" toLane="2" via=":C6_15_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_1_1" dir="s" state="M"/>
    <connection from="C1B1" to="B1B6" fromLane="2" toLane="2" via=":B1_3_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_4_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" dir="L" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_5_1" dir="L" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_7_0" dir="l" state="m"/>
    <connection from="C1C6" to="C6B6" fromLane="1" toLane="1" via=":C6_0_0" dir="r" state="m"/>
    <connection from="C1C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_0" dir="R" state="m"/>
    <connection from="C1C6" to="C6C5" fromLane="2" toLane="2" via=":C6_1_1" dir="R" state="m"/>
    <connection from="C1C6" to="C6D6" fromLane="2" toLane="2" via=":C6_3_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D6" fromLane="1" toLane="1" via=":D1_8_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_9_0" dir="s" state="M"/>
    <connection from="C1D1" to="D1E1" fromLane="2" toLane="2" via=":D1_9_1" dir="s" state="M"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_11_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="2" toLane="2" via=":B2_1_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_3_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_12_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C6" fromLane="1" toLane="1" via=":C1_13_0" dir="R" state="m"/>
    <connection from="C2C1" to="C1C6" fromLane="2" toLane="2" via=":C1_13_1" dir="R" state="m"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_15_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_0_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" dir="L" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="2" toLane="2" via=":C3_1_1" dir="L" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_3_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_8_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_9_0" dir="s" state="M"/>
    <connection from="C2D2" to="D2E2" fromLane="2" toLane="2" via=":D2_9_1" dir="s" state="M"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="2" via=":D2_11_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_13_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="2" toLane="2" via=":B3_13_1" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_15_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_12_0" dir="r" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_13_0" dir="R" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_13_1" dir="R" state="m"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="2" via=":C2_15_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_0_0" dir="r" state="m"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" dir="L" state="m"/>
    <connection from="C3C4" to="C4C5" fromLane="2" toLane="2" via=":C4_1_1" dir="L" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="2" via=":C4_3_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_4_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_5_0" dir="s" state="M"/>
    <connection from="C3D3" to="D3E3" fromLane="2" toLane="2" via=":D3_5_1" dir="s" state="M"/>
    <connection from="C3D3" to="D3D4" fromLane="2" toLane="2" via=":D3_7_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_12_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_13_0" dir="s" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="2" toLane="2" via=":B4_13_1" dir="s" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="2" toLane="2" via=":B4_15_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_8_0" dir="r" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_9_0" dir="R" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="2" toLane="2" via=":C3_9_1" dir="R" state="m"/>
    <connection from="C4C3" to="C3D3" fromLane="2" toLane="2" via=":C3_11_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="1" toLane="1" via=":C5_12_0" dir="r" state="m"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_13_0" dir="L" state="m"/>
    <connection from="C4C5" to="C5C6" fromLane="2" toLane="2" via=":C5_13_1" dir="L" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="2" toLane="2" via=":C5_15_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_4_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_5_0" dir="s" state="M"/>
    <connection from="C4D4" to="D4E4" fromLane="2" toLane="2" via=":D4_5_1" dir="s" state="M"/>
    <connection from="C4D4" to="D4D5" fromLane="2" toLane="2" via=":D4_7_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_8_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5A1" fromLane="1" toLane="1" via=":B5_9_0" dir="s" state="M"/>
    <connection from="C5B5" to="B5A1" fromLane="2" toLane="2" via=":B5_9_1" dir="s" state="M"/>
    <connection from="C5B5" to="B5B4" fromLane="2" toLane="2" via=":B5_11_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="1" toLane="1" via=":C4_8_0" dir="r" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_9_0" dir="R" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="2" toLane="2" via=":C4_9_1" dir="R" state="m"/>
    <connection from="C5C4" to="C4D4" fromLane="2" toLane="2" via=":C4_11_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="1" toLane="1" via=":C6_8_0" dir="r" state="m"/>
    <connection from="C5C6" to="C6C1" fromLane="1" toLane="1" via=":C6_9_0" dir="L" state="m"/>
    <connection from="C5C6" to="C6C1" fromLane="2" toLane="2" via=":C6_9_1" dir="L" state="m"/>
    <connection from="C5C6" to="C6B6" fromLane="2" toLane="2" via=":C6_11_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_0_0" dir="r" state="m"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_1_0" dir="s" state="M"/>
    <connection from="C5D5" to="D5E5" fromLane="2" toLane="2" via=":D5_1_1" dir="s" state="M"/>
    <connection from="C5D5" to="D5D6" fromLane="2" toLane="2" via=":D5_3_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B1" fromLane="1" toLane="1" via=":B6_4_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6A1" fromLane="1" toLane="1" via=":B6_5_0" dir="s" state="M"/>
    <connection from="C6B6" to="B6A1" fromLane="2" toLane="2" via=":B6_5_1" dir="s" state="M"/>
    <connection from="C6B6" to="B6B5" fromLane="2" toLane="2" via=":B6_7_0" dir="l" state="m"/>
    <connection from="C6C1" to="C1D1" fromLane="1" toLane="1" via=":C1_4_0" dir="r" state="m"/>
    <connection from="C6C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" dir="L" state="m"/>
    <connection from="C6C1" to="C1C2" fromLane="2" toLane="2" via=":C1_5_1" dir="L" state="m"/>
    <connection from="C6C1" to="C1B1" fromLane="2" toLane="2" via=":C1_7_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5B5" fromLane="1" toLane="1" via=":C5_4_0" dir="r" state="m"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_5_0" dir="R" state="m"/>
    <connection from="C6C5" to="C5C4" fromLane="2" toLane="2" via=":C5_5_1" dir="R" state="m"/>
    <connection from="C6C5" to="C5D5" fromLane="2" toLane="2" via=":C5_7_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_12_0" dir="r" state="m"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_13_0" dir="s" state="M"/>
    <connection from="C6D6" to="D6E6" fromLane="2" toLane="2" via=":D6_13_1" dir="s" state="M"/>
    <connection from="C6D6" to="D6D1" fromLane="2" toLane="2" via=":D6_15_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_0_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_1_1" dir="s" state="M"/>
    <connection from="D1C1" to="C1C6" fromLane="2" toLane="2" via=":C1_3_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="1" toLane="1" via=":D2_4_0" dir="r" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_5_0" dir="L" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="2" toLane="2" via=":D2_5_1" dir="L" state="m"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_7_0" dir="l" state="m"/>
    <connection from="D1D6" to="D6C6" fromLane="1" toLane="1" via=":D6_0_0" dir="r" state="m"/>
    <connection from="D1D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_0" dir="R" state="m"/>
    <connection from="D1D6" to="D6D5" fromLane="2" toLane="2" via=":D6_1_1" dir="R" state="m"/>
    <connection from="D1D6" to="D6E6" fromLane="2" toLane="2" via=":D6_3_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E6" fromLane="1" toLane="1" via=":E1_3_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="2" toLane="2" via=":E1_4_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_0_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_1_1" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_3_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_12_0" dir="r" state="m"/>
    <connection from="D2D1" to="D1D6" fromLane="1" toLane="1" via=":D1_13_0" dir="R" state="m"/>
    <connection from="D2D1" to="D1D6" fromLane="2" toLane="2" via=":D1_13_1" dir="R" state="m"/>
    <connection from="D2D1" to="D1E1" fromLane="2" toLane="2" via=":D1_15_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="1" toLane="1" via=":D3_0_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_1_0" dir="L" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="2" toLane="2" via=":D3_1_1" dir="L" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="2" via=":D3_3_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_3_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="2" toLane="2" via=":E2_4_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_12_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_13_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="2" toLane="2" via=":C3_13_1" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_15_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_12_0" dir="r" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_13_0" dir="R" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="2" toLane="2" via=":D2_13_1" dir="R" state="m"/>
    <connection from="D3D2" to="D2E2" fromLane="2" toLane="2" via=":D2_15_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_0_0" dir="r" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_1_0" dir="L" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="2" toLane="2" via=":D4_1_1" dir="L" state="m"/>
    <connection from="D3D4" to="D4C4" fromLane="2" toLane="2" via=":D4_3_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_3_0" dir="r" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="2" toLane="2" via=":E3_4_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_12_0" dir="r" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_13_0" dir="s" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="2" toLane="2" via=":C4_13_1" dir="s" state="M"/>
    <connection from="D4C4" to="C4C3" fromLane="2" toLane="2" via=":C4_15_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_8_0" dir="r" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_9_0" dir="R" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="2" toLane="2" via=":D3_9_1" dir="R" state="m"/>
    <connection from="D4D3" to="D3E3" fromLane="2" toLane="2" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5E5" fromLane="1" toLane="1" via=":D5_12_0" dir="r" state="m"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_13_0" dir="L" state="m"/>
    <connection from="D4D5" to="D5D6" fromLane="2" toLane="2" via=":D5_13_1" dir="L" state="m"/>
    <connection from="D4D5" to="D5C5" fromLane="2" toLane="2" via=":D5_15_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_3_0" dir="r" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="2" toLane="2" via=":E4_4_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_8_0" dir="r" state="m"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_9_0" dir="s" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="2" toLane="2" via=":C5_9_1" dir="s" state="M"/>
    <connection from="D5C5" to="C5C4" fromLane="2" toLane="2" via=":C5_11_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4C4" fromLane="1" toLane="1" via=":D4_8_0" dir="r" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_9_0" dir="R" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="2" toLane="2" via=":D4_9_1" dir="R" state="m"/>
    <connection from="D5D4" to="D4E4" fromLane="2" toLane="2" via=":D4_11_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6E6" fromLane="1" toLane="1" via=":D6_8_0" dir="r" state="m"/>
    <connection from="D5D6" to="D6D1" fromLane="1" toLane="1" via=":D6_9_0" dir="L" state="m"/>
    <connection from="D5D6" to="D6D1" fromLane="2" toLane="2" via=":D6_9_1" dir="L" state="m"/>
    <connection from="D5D6" to="D6C6" fromLane="2" toLane="2" via=":D6_11_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_0_0" dir="r" state="m"/>
    <connection from="D5E5" to="E5E6" fromLane="2" toLane="2" via=":E5_1_0" dir="l" state="m"/>
    <connection from="D6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_4_0" dir="r" state="m"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_5_0" dir="s" state="M"/>
    <connection from="D6C6" to="C6B6" fromLane="2" toLane="2" via=":C6_5_1" dir="s" state="M"/>
    <connection from="D6C6" to="C6C5" fromLane="2" toLane="2" via=":C6_7_0" dir="l" state="m"/>
    <connection from="D6D1" to="D1E1" fromLane="1" toLane="1" via=":D1_4_0" dir="r" state="m"/>
    <connection from="D6D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_0" dir="L" state="m"/>
    <connection from="D6D1" to="D1D2" fromLane="2" toLane="2" via=":D1_5_1" dir="L" state="m"/>
    <connection from="D6D1" to="D1C1" fromLane="2" toLane="2" via=":D1_7_0" dir="l" state="m"/>
    <connection from="D6D5" to="D5C5" fromLane="1" toLane="1" via=":D5_4_0" dir="r" state="m"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_5_0" dir="R" state="m"/>
    <connection from="D6D5" to="D5D4" fromLane="2" toLane="2" via=":D5_5_1" dir="R" state="m"/>
    <connection from="D6D5" to="D5E5" fromLane="2" toLane="2" via=":D5_7_0" dir="l" state="m"/>
    <connection from="D6E6" to="E6E5" fromLane="1" toLane="1" via=":E6_6_0" dir="r" state="m"/>
    <connection from="D6E6" to="E6E1" fromLane="2" toLane="2" via=":E6_7_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_0_0" dir="r" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_1_0" dir="s" state="M"/>
    <connection from="E1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_1_1" dir="s" state="M"/>
    <connection from="E1D1" to="D1D6" fromLane="2" toLane="2" via=":D1_3_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_0_0" dir="L" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="2" toLane="2" via=":E2_0_1" dir="L" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="2" toLane="2" via=":E2_2_0" dir="l" state="m"/>
    <connection from="E1E6" to="E6D6" fromLane="1" toLane="1" via=":E6_0_0" dir="r" state="m"/>
    <connection from="E1E6" to="E6E5" fromLane="1" toLane="1" via=":E6_1_0" dir="R" state="M"/>
    <connection from="E1E6" to="E6E5" fromLane="2" toLane="2" via=":E6_1_1" dir="R" state="M"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_0_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_1_0" dir="s" state="M"/>
    <connection from="E2D2" to="D2C2" fromLane="2" toLane="2" via=":D2_1_1" dir="s" state="M"/>
    <connection from="E2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_3_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_0" dir="r" state="m"/>
    <connection from="E2E1" to="E1E6" fromLane="1" toLane="1" via=":E1_6_0" dir="R" state="M"/>
    <connection from="E2E1" to="E1E6" fromLane="2" toLane="2" via=":E1_6_1" dir="R" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_0_0" dir="L" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="2" toLane="2" via=":E3_0_1" dir="L" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="2" toLane="2" via=":E3_2_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_12_0" dir="r" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_13_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3C3" fromLane="2" toLane="2" via=":D3_13_1" dir="s" state="M"/>
    <connection from="E3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_15_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_0" dir="r" state="m"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_6_0" dir="R" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="2" toLane="2" via=":E2_6_1" dir="R" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_0_0" dir="L" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="2" toLane="2" via=":E4_0_1" dir="L" state="M"/>
    <connection from="E3E4" to="E4D4" fromLane="2" toLane="2" via=":E4_2_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_12_0" dir="r" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_13_0" dir="s" state="M"/>
    <connection from="E4D4" to="D4C4" fromLane="2" toLane="2" via=":D4_13_1" dir="s" state="M"/>
    <connection from="E4D4" to="D4D3" fromLane="2" toLane="2" via=":D4_15_0" dir="l" state="m"/>
    <connection from="E4E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_0" dir="r" state="m"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_6_0" dir="R" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="2" toLane="2" via=":E3_6_1" dir="R" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_5_0" dir="L" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="2" toLane="2" via=":E5_5_1" dir="L" state="M"/>
    <connection from="E4E5" to="E5D5" fromLane="2" toLane="2" via=":E5_7_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_8_0" dir="r" state="m"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_9_0" dir="s" state="M"/>
    <connection from="E5D5" to="D5C5" fromLane="2" toLane="2" via=":D5_9_1" dir="s" state="M"/>
    <connection from="E5D5" to="D5D4" fromLane="2" toLane="2" via=":D5_11_0" dir="l" state="m"/>
    <connection from="E5E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_0" dir="r" state="m"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_6_0" dir="R" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="2" toLane="2" via=":E4_6_1" dir="R" state="M"/>
    <connection from="E5E6" to="E6E1" fromLane="1" toLane="1" via=":E6_3_0" dir="L" state="M"/>
    <connection from="E5E6" to="E6E1" fromLane="2" toLane="2" via=":E6_3_1" dir="L" state="M"/>
    <connection from="E5E6" to="E6D6" fromLane="2" toLane="2" via=":E6_5_0" dir="l" state="m"/>
    <connection from="E6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_4_0" dir="r" state="m"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_0" dir="s" state="M"/>
    <connection from="E6D6" to="D6C6" fromLane="2" toLane="2" via=":D6_5_1" dir="s" state="M"/>
    <connection from="E6D6" to="D6D5" fromLane="2" toLane="2" via=":D6_7_0" dir="l" state="m"/>
    <connection from="E6E1" to="E1E2" fromLane="1" toLane="1" via=":E1_0_0" dir="L" state="M"/>
    <connection from="E6E1" to="E1E2" fromLane="2" toLane="2" via=":E1_0_1" dir="L" state="M"/>
    <connection from="E6E1" to="E1D1" fromLane="2" toLane="2" via=":E1_2_0" dir="l" state="m"/>
    <connection from="E6E5" to="E5D5" fromLane="1" toLane="1" via=":E5_2_0" dir="r" state="m"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_3_0" dir="R" state="M"/>
    <connection from="E6E5" to="E5E4" fromLane="2" toLane="2" via=":E5_3_1" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B6" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_7" to="A1B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_10" to="A1B5" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":A1_11" to="A1B6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_18" to="A1B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_22" to="A1B3" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":A1_23" to="A1B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_24" to="A1B5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_25" to="A1B6" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_28" to="A1B2" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":A1_29" to="A1B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_30" to="A1B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_31" to="A1B5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A1_32" to="A1B6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_32" to="A1B6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_34" to="A1B1" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":A1_35" to="A1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B6" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_8" to="B1B6" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_13" to="B1B6" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B1_13" to="B1B6" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":B1_15" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":B2_7" to="B2A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_12" to="B2A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_13" to="B2B1" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":B2_15" to="B2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":B3_3" to="B3A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="2" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":B3_11" to="B3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_13" to="B3A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="2" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":B4_3" to="B4A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="1" via=":B4_16_0" dir="r" state="m"/>
    <connection from=":B4_16" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_5" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_5" to="B4C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B5" fromLane="0" toLane="2" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":B4_11" to="B4C4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B5" fromLane="0" toLane="1" via=":B4_18_0" dir="r" state="m"/>
    <connection from=":B4_18" to="B4B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_13" to="B4A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="2" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="1" via=":B5_16_0" dir="r" state="m"/>
    <connection from=":B5_16" to="B5B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="2" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":B5_7" to="B5C5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B5_8" to="B5B6" fromLane="0" toLane="1" via=":B5_18_0" dir="r" state="m"/>
    <connection from=":B5_18" to="B5B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_9" to="B5A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_9" to="B5A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B4" fromLane="0" toLane="2" via=":B5_19_0" dir="l" state="m"/>
    <connection from=":B5_19" to="B5B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_13" to="B5B6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B5_13" to="B5B6" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":B5_15" to="B5A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B1" fromLane="0" toLane="1" via=":B6_16_0" dir="r" state="m"/>
    <connection from=":B6_16" to="B6B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_5" to="B6A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B6_5" to="B6A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B6_7" to="B6B5" fromLane="0" toLane="2" via=":B6_17_0" dir="l" state="m"/>
    <connection from=":B6_17" to="B6B5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_9" to="B6B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B6_9" to="B6B1" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":B6_11" to="B6A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B6_12" to="B6B5" fromLane="0" toLane="1" via=":B6_18_0" dir="r" state="m"/>
    <connection from=":B6_18" to="B6B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_13" to="B6C6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B6_13" to="B6C6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B6_15" to="B6B1" fromLane="0" toLane="2" via=":B6_19_0" dir="l" state="m"/>
    <connection from=":B6_19" to="B6B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C6" fromLane="0" toLane="2" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_8" to="C1C6" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_13" to="C1C6" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C1_13" to="C1C6" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":C1_15" to="C1D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="2" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="2" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_13" to="C2C1" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":C2_15" to="C2D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="1" via=":C3_16_0" dir="r" state="m"/>
    <connection from=":C3_16" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="2" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":C3_11" to="C3D3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C4" fromLane="0" toLane="1" via=":C3_18_0" dir="r" state="m"/>
    <connection from=":C3_18" to="C3C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="2" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":C4_3" to="C4B4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="1" via=":C4_16_0" dir="r" state="m"/>
    <connection from=":C4_16" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_5" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_5" to="C4D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="2" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":C4_11" to="C4D4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C5" fromLane="0" toLane="1" via=":C4_18_0" dir="r" state="m"/>
    <connection from=":C4_18" to="C4C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="2" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="1" via=":C5_16_0" dir="r" state="m"/>
    <connection from=":C5_16" to="C5C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_1" to="C5D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="2" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C5_8" to="C5C6" fromLane="0" toLane="1" via=":C5_18_0" dir="r" state="m"/>
    <connection from=":C5_18" to="C5C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C4" fromLane="0" toLane="2" via=":C5_19_0" dir="l" state="m"/>
    <connection from=":C5_19" to="C5C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C5_13" to="C5C6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_13" to="C5C6" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":C5_15" to="C5B5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C1" fromLane="0" toLane="1" via=":C6_16_0" dir="r" state="m"/>
    <connection from=":C6_16" to="C6C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C6_7" to="C6C5" fromLane="0" toLane="2" via=":C6_17_0" dir="l" state="m"/>
    <connection from=":C6_17" to="C6C5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C6_8" to="C6D6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C6_9" to="C6C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C6_9" to="C6C1" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":C6_11" to="C6B6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C6_12" to="C6C5" fromLane="0" toLane="1" via=":C6_18_0" dir="r" state="m"/>
    <connection from=":C6_18" to="C6C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_13" to="C6D6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C6_15" to="C6C1" fromLane="0" toLane="2" via=":C6_19_0" dir="l" state="m"/>
    <connection from=":C6_19" to="C6C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D6" fromLane="0" toLane="2" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_4" to="D1E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":D1_7" to="D1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_8" to="D1D6" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1D6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_9" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_12" to="D1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_13" to="D1D6" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D1_13" to="D1D6" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":D1_15" to="D1E1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="2" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_4" to="D2E2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":D2_7" to="D2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_9" to="D2E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_9" to="D2E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="2" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_12" to="D2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D2_13" to="D2D1" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":D2_15" to="D2E2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_0" to="D3E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D3_1" to="D3D4" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":D3_3" to="D3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D2" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="2" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":D3_11" to="D3E3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D4" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_13" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="2" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_0" to="D4E4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":D4_3" to="D4C4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D4_4" to="D4D3" fromLane="0" toLane="1" via=":D4_16_0" dir="r" state="m"/>
    <connection from=":D4_16" to="D4D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_5" to="D4E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D5" fromLane="0" toLane="2" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4D5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":D4_11" to="D4E4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D5" fromLane="0" toLane="1" via=":D4_18_0" dir="r" state="m"/>
    <connection from=":D4_18" to="D4D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_13" to="D4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_13" to="D4C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_15" to="D4D3" fromLane="0" toLane="2" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D5_0" to="D5D4" fromLane="0" toLane="1" via=":D5_16_0" dir="r" state="m"/>
    <connection from=":D5_16" to="D5D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_1" to="D5E5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D5_1" to="D5E5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="2" via=":D5_17_0" dir="l" state="m"/>
    <connection from=":D5_17" to="D5D6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":D5_7" to="D5E5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D5_8" to="D5D6" fromLane="0" toLane="1" via=":D5_18_0" dir="r" state="m"/>
    <connection from=":D5_18" to="D5D6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D5_9" to="D5C5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D5_11" to="D5D4" fromLane="0" toLane="2" via=":D5_19_0" dir="l" state="m"/>
    <connection from=":D5_19" to="D5D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D5_12" to="D5E5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D5_13" to="D5D6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D5_13" to="D5D6" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":D5_15" to="D5C5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D1" fromLane="0" toLane="1" via=":D6_16_0" dir="r" state="m"/>
    <connection from=":D6_16" to="D6D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D6_7" to="D6D5" fromLane="0" toLane="2" via=":D6_17_0" dir="l" state="m"/>
    <connection from=":D6_17" to="D6D5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D6_8" to="D6E6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_9" to="D6D1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D6_9" to="D6D1" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":D6_11" to="D6C6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D6_12" to="D6D5" fromLane="0" toLane="1" via=":D6_18_0" dir="r" state="m"/>
    <connection from=":D6_18" to="D6D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D6_13" to="D6E6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D6_15" to="D6D1" fromLane="0" toLane="2" via=":D6_19_0" dir="l" state="m"/>
    <connection from=":D6_19" to="D6D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_0" to="E1E2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":E1_2" to="E1D1" fromLane="0" toLane="2" via=":E1_8_0" dir="l" state="m"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_3" to="E1E6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="1" via=":E1_9_0" dir="r" state="m"/>
    <connection from=":E1_9" to="E1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_6" to="E1E6" fromLane="0" toLane="1" via=":E1_10_0" dir="R" state="m"/>
    <connection from=":E1_10" to="E1E6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":E1_6" to="E1E6" fromLane="1" toLane="2" via=":E1_11_0" dir="R" state="m"/>
    <connection from=":E1_11" to="E1E6" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":E2_0" to="E2E3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":E2_2" to="E2D2" fromLane="0" toLane="2" via=":E2_8_0" dir="l" state="m"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_3" to="E2E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="1" via=":E2_9_0" dir="r" state="m"/>
    <connection from=":E2_9" to="E2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_6" to="E2E1" fromLane="0" toLane="1" via=":E2_10_0" dir="R" state="m"/>
    <connection from=":E2_10" to="E2E1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":E2_6" to="E2E1" fromLane="1" toLane="2" via=":E2_11_0" dir="R" state="m"/>
    <connection from=":E2_11" to="E2E1" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":E3_0" to="E3E4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":E3_2" to="E3D3" fromLane="0" toLane="2" via=":E3_8_0" dir="l" state="m"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_3" to="E3E2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="1" via=":E3_9_0" dir="r" state="m"/>
    <connection from=":E3_9" to="E3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_6" to="E3E2" fromLane="0" toLane="1" via=":E3_10_0" dir="R" state="m"/>
    <connection from=":E3_10" to="E3E2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":E3_6" to="E3E2" fromLane="1" toLane="2" via=":E3_11_0" dir="R" state="m"/>
    <connection from=":E3_11" to="E3E2" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":E4_0" to="E4E5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E4_0" to="E4E5" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":E4_2" to="E4D4" fromLane="0" toLane="2" via=":E4_8_0" dir="l" state="m"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_3" to="E4E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="1" via=":E4_9_0" dir="r" state="m"/>
    <connection from=":E4_9" to="E4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_6" to="E4E3" fromLane="0" toLane="1" via=":E4_10_0" dir="R" state="m"/>
    <connection from=":E4_10" to="E4E3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":E4_6" to="E4E3" fromLane="1" toLane="2" via=":E4_11_0" dir="R" state="m"/>
    <connection from=":E4_11" to="E4E3" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":E5_0" to="E5E4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E6" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":E5_2" to="E5D5" fromLane="0" toLane="1" via=":E5_8_0" dir="r" state="m"/>
    <connection from=":E5_8" to="E5D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E5_3" to="E5E4" fromLane="0" toLane="1" via=":E5_9_0" dir="R" state="m"/>
    <connection from=":E5_9" to="E5E4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":E5_3" to="E5E4" fromLane="1" toLane="2" via=":E5_10_0" dir="R" state="m"/>
    <connection from=":E5_10" to="E5E4" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":E5_5" to="E5E6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E5_5" to="E5E6" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":E5_7" to="E5D5" fromLane="0" toLane="2" via=":E5_11_0" dir="l" state="m"/>
    <connection from=":E5_11" to="E5D5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="1" via=":E6_8_0" dir="r" state="m"/>
    <connection from=":E6_8" to="E6D6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="1" via=":E6_9_0" dir="R" state="m"/>
    <connection from=":E6_9" to="E6E5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":E6_1" to="E6E5" fromLane="1" toLane="2" via=":E6_10_0" dir="R" state="m"/>
    <connection from=":E6_10" to="E6E5" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":E6_3" to="E6E1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E6_3" to="E6E1" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="0" toLane="2" via=":E6_11_0" dir="l" state="m"/>
    <connection from=":E6_11" to="E6D6" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E6_6" to="E6E5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E6_7" to="E6E1" fromLane="0" toLane="2" dir="l" state="M"/>

    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c4" to=":A1_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c5" to=":A1_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w0" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w3" to="A1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w4" to=":A1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w4" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A1" to=":A1_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w5" to=":A1_c4" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w5" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A1" to=":A1_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w3" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w3" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w0" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w2" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w3" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c3" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w0" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w2" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w3" to=":B4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w3" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c0" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c1" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c2" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c3" to=":B5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w0" to=":B5_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w0" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B5" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w1" to=":B5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w1" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6B5" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w2" to=":B5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w2" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5B5" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w3" to=":B5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w3" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B5" to=":B5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c0" to=":B6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c1" to=":B6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c2" to=":B6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c3" to=":B6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w0" to=":B6_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w0" to="B6A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B6" to=":B6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w1" to=":B6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w1" to="B6B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6B6" to=":B6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w2" to=":B6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w2" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B6" to=":B6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w3" to=":B6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w3" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B6" to=":B6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w3" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w0" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w2" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w3" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w0" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w2" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w3" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c3" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w0" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w2" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w3" to=":C4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w3" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c0" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c1" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c2" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c3" to=":C5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w0" to=":C5_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C5_w0" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5C5" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w1" to=":C5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C5_w1" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6C5" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w2" to=":C5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C5_w2" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5C5" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w3" to=":C5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C5_w3" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C5" to=":C5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c0" to=":C6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c1" to=":C6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c2" to=":C6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c3" to=":C6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w0" to=":C6_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C6_w0" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C6" to=":C6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w1" to=":C6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C6_w1" to="C6C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6C6" to=":C6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w2" to=":C6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C6_w2" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C6" to=":C6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w3" to=":C6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C6_w3" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6C6" to=":C6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w0" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w1" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w2" to="D1D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w3" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c3" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w0" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w1" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w2" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w3" to=":D2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w3" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w0" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w2" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w3" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c3" to=":D4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w0" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w2" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w3" to=":D4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w3" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4D4" to=":D4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c0" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c1" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c2" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c3" to=":D5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w0" to=":D5_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w0" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5D5" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w1" to=":D5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w1" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6D5" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w2" to=":D5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w2" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5D5" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w3" to=":D5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w3" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D5" to=":D5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c0" to=":D6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c1" to=":D6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c2" to=":D6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c3" to=":D6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w0" to=":D6_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w0" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D6" to=":D6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w1" to=":D6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w1" to="D6D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E6D6" to=":D6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w2" to=":D6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w2" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D6" to=":D6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w3" to=":D6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w3" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6D6" to=":D6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E1_w0" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E6E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E1_w1" to="E1E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E1_w2" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c0" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c1" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to=":E2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E2_w0" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w1" to=":E2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E2_w1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2E2" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w2" to=":E2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E2_w2" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c0" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c1" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c2" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to=":E3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E3_w0" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w1" to=":E3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E3_w1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3E3" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w2" to=":E3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E3_w2" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E3" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c0" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c1" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c2" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w0" to=":E4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E4_w0" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E4" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w1" to=":E4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E4_w1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4E4" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w2" to=":E4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E4_w2" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5E4" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c0" to=":E5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c1" to=":E5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c2" to=":E5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w0" to=":E5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E5_w0" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5E5" to=":E5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w1" to=":E5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E5_w1" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E6E5" to=":E5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w2" to=":E5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E5_w2" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E5" to=":E5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_c0" to=":E6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_c1" to=":E6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_c2" to=":E6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_w0" to=":E6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E6_w0" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E6" to=":E6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_w1" to=":E6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E6_w1" to="E6E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5E6" to=":E6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_w2" to=":E6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E6_w2" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6E6" to=":E6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
