<?xml version="1.0"?>
<!-- A 4 m x 2 m heightfield: flat for x < 0.5 m, then gentle bumps of ±1.5 cm (10 cm grid).
     Heights in bumps_heights.txt, rows along y, columns along x. -->
<skate_world name="bumps" format="1">
  <ground height="-0.05" friction="0.8"/>
  <heightfield origin="-1 -1" spacing="0.1 0.1" columns="41" rows="21" file="bumps_heights.txt" friction="0.8"/>
</skate_world>
