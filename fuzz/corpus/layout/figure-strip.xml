<?xml version="1.0" encoding="UTF-8"?>
<!-- One row as wide as a two-column paper's text (180 mm), for SVG/PDF figures:
     no header or footer, tight margins; with more panels than fit, every
     further row is a page of its own (stacked in SVG and PNG). -->
<layout name="figure-strip" description="One row, 180 mm wide, for figures in papers">
  <page width="180mm" height="40mm"/>
  <margins top="2mm" right="1.5mm" bottom="1.5mm" left="1.5mm"/>
  <panels height="30mm" gutter="2mm" row-gutter="0mm" rows="1"/>
  <caption height="5.5mm" text="{first}–{last} · {time}"/>
</layout>
