// The few WASI calls the decoder's module imports (wasi-libc's stdio: only ever used for
// diagnostics). Browsers have no WASI and Node's is experimental, so a dozen lines do it:
// writes go to the console, nothing else is reachable.
const ERRNO_SUCCESS = 0;
const ERRNO_BADF = 8;
const ERRNO_SPIPE = 70;

export function wasiImports(memoryRef) {
  const pending = { 1: '', 2: '' };
  return {
    wasi_snapshot_preview1: {
      fd_write(fd, iovs, iovsLen, nwritten) {
        if (fd !== 1 && fd !== 2) return ERRNO_BADF;
        const view = new DataView(memoryRef.memory.buffer);
        let total = 0;
        for (let i = 0; i < iovsLen; ++i) {
          const ptr = view.getUint32(iovs + 8 * i, true);
          const len = view.getUint32(iovs + 8 * i + 4, true);
          pending[fd] += new TextDecoder().decode(new Uint8Array(memoryRef.memory.buffer, ptr, len));
          total += len;
        }
        const lines = pending[fd].split('\n');
        pending[fd] = lines.pop();
        for (const line of lines) (fd === 2 ? console.warn : console.log)(`semiwave: ${line}`);
        view.setUint32(nwritten, total, true);
        return ERRNO_SUCCESS;
      },
      fd_close: () => ERRNO_SUCCESS,
      fd_seek: () => ERRNO_SPIPE,
      fd_fdstat_get: () => ERRNO_BADF,
      proc_exit(code) {
        throw new WebAssembly.RuntimeError(`exit(${code})`);
      },
    },
  };
}
