<?xml version="1.0" encoding="UTF-8"?>
<!-- A US comic book page: 6 5/8 × 10 1/4 in trim with 1/8 in bleed all round
     (the output page is 6 7/8 × 10 1/2 in), the live area inside half-inch margins. -->
<layout name="comic-book" description="US comic book page with bleed: three tiers of panels">
  <page size="Comic" bleed="0.125in"/>
  <margins top="0.5in" right="0.45in" bottom="0.45in" left="0.45in"/>
  <panels height="2.45in" gutter="0.12in" row-gutter="0.14in" rows="auto"/>
  <caption height="0.3in" text="{first}–{last}&#10;{time}"/>
  <header height="0.4in">
    <center>{title}</center>
  </header>
  <footer height="0.25in">
    <center>{page}</center>
  </footer>
</layout>
