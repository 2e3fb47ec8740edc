<?xml version="1.0" encoding="UTF-8"?>
<connections version="1.9">
    <crossing node="P1" edges="a_e a_w"/>
    <crossing node="P1" edges="b_e b_w"/>
    <crossing node="P1" edges="n_in n_out"/>
    <crossing node="P1" edges="s_in s_out"/>
    <!-- mid-block zebra crossing (unsignalized, pedestrians have priority) -->
    <crossing node="P2" edges="c_e c_w" priority="true"/>
</connections>
