<?xml version="1.0" encoding="UTF-8"?>
<!-- A motion library as a book (dyncomic catalog): A4 portrait, a motion per
     row as its full-frame comic, its description in the caption band. -->
<layout name="a4-catalog" description="A4 portrait catalog: a motion per row, its heading above, its description below">
  <page size="A4" orientation="portrait"/>
  <margins top="12mm" right="12mm" bottom="11mm" left="12mm"/>
  <panels height="28mm" gutter="2.5mm" row-gutter="5mm" rows="auto"/>
  <caption height="5mm" text=""/>
  <header height="8mm">
    <left>{title}</left>
  </header>
  <footer height="6mm">
    <center>page {page} of {pages}</center>
  </footer>
</layout>
