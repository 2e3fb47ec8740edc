<?xml version="1.0" encoding="UTF-8"?>
<connections version="1.9">
    <connection from="hw0" to="hw1" fromLane="0" toLane="1"/>
    <connection from="hw0" to="hw1" fromLane="1" toLane="2"/>
    <connection from="ramp" to="hw1" fromLane="0" toLane="0"/>
    <connection from="hw1" to="hw2" fromLane="1" toLane="0"/>
    <connection from="hw1" to="hw2" fromLane="2" toLane="1"/>
</connections>
