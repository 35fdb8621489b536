<?xml version="1.0" encoding="UTF-8"?>
<!-- For print and for papers: white, thin square frames, a serif face (Linux
     Libertine), and trajectories told apart by dash as well as colour
     (Okabe–Ito vermillion and blue), so a greyscale print keeps them apart. -->
<template name="paper" description="Print- and greyscale-safe: thin frames, Linux Libertine, dashed second trajectory">
  <page color="#ffffff"/>
  <panel fill="#ffffff" frame="square" frame-color="#4d4d4d" frame-width="0.5pt" padding="4pt"/>
  <figure color="#262626" left-color="#8f8f8f"
          width="1.8pt" head-scale="0.95" ghost-lightest="0.25" halo="0.7pt"
          far-side-fade="0">
    <subject color="#5c5c5c" left-color="#b8b8b8"/>
  </figure>
  <trajectories cue="arrow" cue-size="4pt">
    <first color="#d55e00" width="1.1pt"/>
    <second color="#0072b2" width="1.1pt" dash="2.6pt 1.4pt"/>
  </trajectories>
  <ground style="line" color="#9a9a9a" width="0.5pt"/>
  <fonts file="linux-libertine/LinLibertine_R.otf">
    <caption size="7pt" color="#1a1a1a" align="center"/>
    <header file="linux-libertine/LinLibertine_RB.otf" size="10.5pt" color="#000000"/>
    <footer file="linux-libertine/LinLibertine_RI.otf" size="8pt" color="#333333"/>
  </fonts>
  <timebar axis-color="#1a1a1a" link-color="#b0b0b0" axis-width="0.6pt"/>
</template>
