<?xml version="1.0" encoding="UTF-8"?>
<!-- The comic look: bold ink frames with round corners, Comic Neue lettering,
     black figures with shadows, red and blue motion lines. -->
<template name="classic" description="Comic look: ink frames, Comic Neue, red and blue motion lines">
  <page color="#fbf7ee"/>
  <panel fill="#ffffff" frame="rounded" frame-color="#151515" frame-width="1.6pt"
         corner-radius="4pt" padding="5pt"/>
  <figure color="#141414" left-color="#7f7f7f"
          width="2.4pt" head-scale="1.0" ghost-lightest="0.22" halo="0.9pt"
          far-side-fade="0">
    <subject color="#8a3414" left-color="#cf9a80"/>
  </figure>
  <trajectories cue="arrow+taper" cue-size="5pt">
    <first color="#e0262f" width="1.5pt"/>
    <second color="#1f5fd6" width="1.5pt"/>
  </trajectories>
  <ground style="shadow" color="#b9b3a6"/>
  <fonts file="comic-neue/ComicNeue-Regular.otf">
    <caption size="7pt" color="#262626" align="center"/>
    <header file="comic-neue/ComicNeue-Bold.otf" size="12pt" color="#111111"/>
    <footer size="8pt" color="#4a4a4a"/>
  </fonts>
  <timebar axis-color="#151515" link-color="#b9b3a6" axis-width="1pt"/>
</template>
