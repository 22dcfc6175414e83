//! What differs between the machines: where text goes, how the firmware
//! tells QEMU its exit status, and how to read the stack pointer.
//!
//! - Arm (mps2-an386, mps2-an385, lm3s6965evb, microbit): semihosting
//!   (`qemu-system-arm -semihosting-config enable=on,target=native`); the
//!   exit status is `SYS_EXIT` with `ADP_Stopped_ApplicationExit` or not.
//! - RISC-V `virt`: the NS16550 UART at 0x1000_0000 for text and the
//!   SiFive test device at 0x10_0000 to stop QEMU with a status.

#[cfg(target_arch = "arm")]
mod imp {
    pub fn write_str(s: &str) {
        cortex_m_semihosting::hprint!("{}", s);
    }

    pub fn exit(success: bool) -> ! {
        use cortex_m_semihosting::debug;
        debug::exit(if success {
            debug::EXIT_SUCCESS
        } else {
            debug::EXIT_FAILURE
        });
        // Semihosting disabled: nothing stops us, so park the core.
        loop {
            cortex_m::asm::wfi();
        }
    }

    #[inline(always)]
    pub fn stack_pointer() -> usize {
        let sp: usize;
        // SAFETY: reads a register, touches no memory.
        unsafe { core::arch::asm!("mov {}, sp", out(reg) sp, options(nomem, nostack)) };
        sp
    }
}

#[cfg(target_arch = "riscv32")]
mod imp {
    /// NS16550A transmit holding register and line status register.
    const UART_THR: *mut u8 = 0x1000_0000 as *mut u8;
    const UART_LSR: *const u8 = 0x1000_0005 as *const u8;
    const LSR_THR_EMPTY: u8 = 1 << 5;
    /// SiFive test device ("sifive,test1"): 0x5555 = pass, 0x3333 | code << 16 = fail.
    const TEST_DEVICE: *mut u32 = 0x0010_0000 as *mut u32;

    pub fn write_str(s: &str) {
        for b in s.bytes() {
            // SAFETY: the virt machine maps its UART here.
            unsafe {
                while core::ptr::read_volatile(UART_LSR) & LSR_THR_EMPTY == 0 {}
                core::ptr::write_volatile(UART_THR, b);
            }
        }
    }

    pub fn exit(success: bool) -> ! {
        let code = if success { 0x5555 } else { (1 << 16) | 0x3333 };
        // SAFETY: the virt machine maps its test device here.
        unsafe { core::ptr::write_volatile(TEST_DEVICE, code) };
        loop {
            core::hint::spin_loop();
        }
    }

    #[inline(always)]
    pub fn stack_pointer() -> usize {
        let sp: usize;
        // SAFETY: reads a register, touches no memory.
        unsafe { core::arch::asm!("mv {}, sp", out(reg) sp, options(nomem, nostack)) };
        sp
    }
}

pub use imp::{exit, stack_pointer, write_str};

/// The machine this image was built for, for the report.
pub const TARGET: &str = if cfg!(target_arch = "riscv32") {
    "riscv32imac"
} else if cfg!(target_abi = "eabihf") {
    "thumbv7em-none-eabihf"
} else {
    "thumbv6m-none-eabi"
};

/// The kernel's math backend in this image.
pub const BACKEND: &str = if cfg!(feature = "libm") {
    "libm"
} else {
    "micromath"
};
