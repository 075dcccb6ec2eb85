//! A linux64 binary checked before it is loaded, by reading its bytes: an ELF file of class
//! 64-bit, little-endian, a shared object for x86_64, and long enough for every segment and
//! table its headers name. dlopen of a truncated file maps segments past the end of the
//! file and the process dies of SIGBUS when it touches them; this turns that into an error.

use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

/// Size of the ELF64 file header (bytes).
const HEADER_BYTES: usize = 64;
/// Size of an ELF64 program header (bytes).
const PROGRAM_HEADER_BYTES: u64 = 56;
/// `e_machine` of x86_64.
const EM_X86_64: u16 = 62;
/// `e_type` of a shared object.
const ET_DYN: u16 = 3;

fn u16_at(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}

fn u64_at(b: &[u8], at: usize) -> u64 {
    let mut word = [0u8; 8];
    word.copy_from_slice(&b[at..at + 8]);
    u64::from_le_bytes(word)
}

fn machine_name(machine: u16) -> &'static str {
    match machine {
        3 => "x86 (32-bit)",
        40 => "ARM",
        62 => "x86_64",
        183 => "aarch64",
        243 => "RISC-V",
        _ => "another machine",
    }
}

/// Checks the file header `h` of a file of `len` bytes; returns (phoff, phnum).
fn check_header(h: &[u8], len: u64) -> Result<(u64, u64), String> {
    if h.len() >= 4 && h[..4] != *b"\x7fELF" {
        return Err(format!(
            "not an ELF file (it starts with {:02x} {:02x} {:02x} {:02x}, not 7f 45 4c 46)",
            h[0], h[1], h[2], h[3]
        ));
    }
    if h.len() < HEADER_BYTES {
        return Err(format!(
            "the file has only {} bytes: too short for an ELF header",
            h.len()
        ));
    }
    if h[4] != 2 {
        return Err(format!(
            "a {} ELF file; linux64 needs class 64-bit (ELF class {})",
            if h[4] == 1 { "32-bit" } else { "bad-class" },
            h[4]
        ));
    }
    if h[5] != 1 {
        return Err("a big-endian ELF file; x86_64 is little-endian".into());
    }
    let machine = u16_at(h, 18);
    if machine != EM_X86_64 {
        return Err(format!(
            "built for {} (ELF machine {machine}), not x86_64",
            machine_name(machine)
        ));
    }
    let kind = u16_at(h, 16);
    if kind != ET_DYN {
        return Err(format!(
            "not a shared object (ELF type {kind}; a shared object is {ET_DYN})"
        ));
    }
    let (phoff, phentsize, phnum) = (u64_at(h, 32), u16_at(h, 54), u64::from(u16_at(h, 56)));
    let (shoff, shentsize, shnum) = (u64_at(h, 40), u16_at(h, 58), u64::from(u16_at(h, 60)));
    if phnum > 0 && u64::from(phentsize) != PROGRAM_HEADER_BYTES {
        return Err(format!(
            "program headers of {phentsize} bytes (ELF64 has {PROGRAM_HEADER_BYTES})"
        ));
    }
    let table_end =
        |off: u64, size: u64, n: u64| size.checked_mul(n).and_then(|t| t.checked_add(off));
    match table_end(phoff, PROGRAM_HEADER_BYTES, phnum) {
        Some(end) if end <= len => {}
        end => {
            return Err(format!(
                "truncated: the program header table ends at byte {} but the file has {len} bytes",
                end.map_or("beyond 2^64".into(), |e| e.to_string())
            ));
        }
    }
    if shoff != 0 {
        match table_end(shoff, u64::from(shentsize), shnum) {
            Some(end) if end <= len => {}
            end => {
                return Err(format!(
                    "truncated: the section header table ends at byte {} but the file has {len} bytes",
                    end.map_or("beyond 2^64".into(), |e| e.to_string())
                ));
            }
        }
    }
    Ok((phoff, phnum))
}

/// Checks the program headers `table` (phnum × 56 bytes) against a file of `len` bytes.
fn check_segments(table: &[u8], len: u64) -> Result<(), String> {
    for (k, ph) in table
        .chunks_exact(PROGRAM_HEADER_BYTES as usize)
        .enumerate()
    {
        let (offset, size) = (u64_at(ph, 8), u64_at(ph, 32));
        let end = offset.checked_add(size);
        if end.is_none_or(|e| e > len) {
            return Err(format!(
                "truncated: program header {k} (type {:#x}) covers the file up to byte {} but the file has {len} bytes",
                u32::from_le_bytes([ph[0], ph[1], ph[2], ph[3]]),
                end.map_or("beyond 2^64".into(), |e| e.to_string())
            ));
        }
    }
    Ok(())
}

/// Why the file at `path` cannot be a loadable linux64 (x86_64) shared object, or `Ok`.
pub fn check(path: &Path) -> Result<(), String> {
    let io = |e: std::io::Error| format!("cannot read it: {e}");
    let mut file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    let mut header = Vec::with_capacity(HEADER_BYTES);
    file.by_ref()
        .take(HEADER_BYTES as u64)
        .read_to_end(&mut header)
        .map_err(io)?;
    let (phoff, phnum) = check_header(&header, len)?;
    let mut table = vec![0u8; (phnum * PROGRAM_HEADER_BYTES) as usize];
    file.seek(SeekFrom::Start(phoff)).map_err(io)?;
    file.read_exact(&mut table).map_err(io)?;
    check_segments(&table, len)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A minimal ELF64 x86_64 shared-object header with one program header covering bytes
    /// 0..`covered` of a file of `len` bytes.
    fn elf(covered: u64, len: usize) -> Vec<u8> {
        let mut b = vec![0u8; len.max(HEADER_BYTES + 56)];
        b[..4].copy_from_slice(b"\x7fELF");
        b[4] = 2;
        b[5] = 1;
        b[16..18].copy_from_slice(&ET_DYN.to_le_bytes());
        b[18..20].copy_from_slice(&EM_X86_64.to_le_bytes());
        b[32..40].copy_from_slice(&64u64.to_le_bytes());
        b[54..56].copy_from_slice(&56u16.to_le_bytes());
        b[56..58].copy_from_slice(&1u16.to_le_bytes());
        b[64..68].copy_from_slice(&1u32.to_le_bytes());
        b[64 + 32..64 + 40].copy_from_slice(&covered.to_le_bytes());
        b.truncate(len.max(HEADER_BYTES + 56));
        b
    }

    fn verdict(bytes: &[u8]) -> Result<(), String> {
        let (phoff, phnum) = check_header(bytes, bytes.len() as u64)?;
        let start = phoff as usize;
        let end = start + (phnum * PROGRAM_HEADER_BYTES) as usize;
        check_segments(&bytes[start..end], bytes.len() as u64)
    }

    #[test]
    fn a_complete_file_passes_and_a_short_one_names_the_segment() {
        assert_eq!(verdict(&elf(4000, 4000)), Ok(()));
        let m = verdict(&elf(4000, 3000)).expect_err("truncated");
        assert!(
            m.contains("program header 0 (type 0x1) covers the file up to byte 4000 but the file has 3000 bytes"),
            "{m}"
        );
    }

    #[test]
    fn other_kinds_of_file_are_named() {
        let mut b = elf(200, 200);
        b[18] = 183;
        assert!(verdict(&b).expect_err("aarch64").contains("aarch64"));
        let mut b = elf(200, 200);
        b[16] = 2;
        assert!(
            verdict(&b)
                .expect_err("exec")
                .contains("not a shared object")
        );
        assert!(
            verdict(b"text")
                .expect_err("text")
                .contains("not an ELF file")
        );
        assert!(
            verdict(b"\x7fELF\x02")
                .expect_err("short")
                .contains("too short")
        );
    }
}
