/* QEMU mps2-an385 / mps2-an386 (Cortex-M3 / Cortex-M4F, ARM AN385/AN386 FPGA
   images): 4 MiB ZBT SSRAM1 at 0x0 holds code and the vector table, 4 MiB
   SSRAM2/3 at 0x2000_0000 is data RAM. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
