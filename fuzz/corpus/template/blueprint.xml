<?xml version="1.0" encoding="UTF-8"?>
<!-- For slides and screens: light figures on a dark blueprint ground, amber and
     cyan motion lines, DejaVu Sans. -->
<template name="blueprint" description="Light on dark for slides: blueprint blue, amber and cyan lines, DejaVu Sans">
  <page color="#0e2440"/>
  <panel fill="#153259" frame="square" frame-color="#7fa6d6" frame-width="0.8pt" padding="5pt"/>
  <figure color="#f2f6fb" left-color="#8ea9cf"
          width="2.1pt" head-scale="1.0" ghost-lightest="0.3" halo="0.8pt"
          far-side-fade="0">
    <subject color="#ffc96b" left-color="#b59052"/>
  </figure>
  <trajectories cue="arrow+taper" cue-size="4.5pt">
    <first color="#ffb000" width="1.4pt"/>
    <second color="#41d3ff" width="1.4pt"/>
  </trajectories>
  <ground style="line" color="#4f77a8" width="0.6pt"/>
  <fonts file="dejavu/DejaVuSans.ttf">
    <caption size="6.5pt" color="#c9d8ea" align="center"/>
    <header file="dejavu/DejaVuSans-Bold.ttf" size="10pt" color="#ffffff"/>
    <footer size="7pt" color="#9fb6d4"/>
  </fonts>
  <timebar axis-color="#c9d8ea" link-color="#4f77a8" axis-width="0.8pt"/>
</template>
