/* mps2-an386: 4 MiB SSRAM at 0x0 for code, 4 MiB at 0x2000_0000 for data */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM : ORIGIN = 0x20000000, LENGTH = 4M
}
