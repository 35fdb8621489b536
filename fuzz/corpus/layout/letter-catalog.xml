<?xml version="1.0" encoding="UTF-8"?>
<!-- A motion library as a book (dyncomic catalog): US Letter portrait, a
     motion per row as its full-frame comic, its description in the caption band. -->
<layout name="letter-catalog" description="US Letter portrait catalog: a motion per row, its heading above, its description below">
  <page size="Letter" orientation="portrait"/>
  <margins top="0.5in" right="0.5in" bottom="0.45in" left="0.5in"/>
  <panels height="1.1in" gutter="0.1in" row-gutter="0.2in" rows="auto"/>
  <caption height="0.2in" text=""/>
  <header height="0.3in">
    <left>{title}</left>
  </header>
  <footer height="0.25in">
    <center>page {page} of {pages}</center>
  </footer>
</layout>
