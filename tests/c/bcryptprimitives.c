/* A stand-in for Windows' bcryptprimitives.dll, for running the win64 binaries under wine 8,
 * which lacks that DLL. Rust's standard library on Windows takes its random bytes (the seed of
 * HashMap's hasher) from ProcessPrng in it; every Windows since 10 has it. This stub forwards to
 * RtlGenRandom (advapi32's SystemFunction036), which wine has. It sits next to the test host
 * only; it is never shipped in an FMU. tests/tests/cross_platform.rs builds it with mingw-w64.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000u ? 0x40000000u : (ULONG)len;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
