/* The smallest map of the Cortex-M machines the thumbv6m image runs on:
   QEMU microbit (nRF51822, Cortex-M0: 256 KiB flash at 0x0, 16 KiB RAM at
   0x2000_0000). It also fits lm3s6965evb (256 KiB / 64 KiB) and mps2-an385
   (4 MiB / 4 MiB), so one image boots on all three. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   : ORIGIN = 0x20000000, LENGTH = 16K
}
