/* tslint:disable */
/* eslint-disable */

/**
 * The whole flutter analysis of a configuration. `on_progress(stage)` is called as
 * each stage starts (mesh, influence, factorise, eigenanalysis, rom, structure,
 * coupling, sweep); `timings` are milliseconds per stage from `performance.now()`
 * where available.
 */
export function analyze(config: any, on_progress?: Function | null): any;

/**
 * The default configuration: the paper's case B, wing alone, aspect ratio 2, coarse mesh.
 */
export function defaultConfig(): any;

/**
 * The 2-D typical section of the same Table 1 parameters (`aero`: "theodorsen",
 * "jones" or "steady"), for the page's overlay.
 */
export function typicalSection(config: any, aero: string): any;

/**
 * Validates a (possibly partial) configuration and returns it completed with the
 * defaults; throws an `Error` naming the first invalid field.
 */
export function validateConfig(config: any): any;

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly analyze: (a: any, b: number) => [number, number, number];
    readonly defaultConfig: () => [number, number, number];
    readonly typicalSection: (a: any, b: number, c: number) => [number, number, number];
    readonly validateConfig: (a: any) => [number, number, number];
    readonly __wbindgen_malloc: (a: number, b: number) => number;
    readonly __wbindgen_realloc: (a: number, b: number, c: number, d: number) => number;
    readonly __wbindgen_free: (a: number, b: number, c: number) => void;
    readonly __wbindgen_exn_store: (a: number) => void;
    readonly __externref_table_alloc: () => number;
    readonly __wbindgen_externrefs: WebAssembly.Table;
    readonly __externref_table_dealloc: (a: number) => void;
    readonly __wbindgen_start: () => void;
}

export type SyncInitInput = BufferSource | WebAssembly.Module;

/**
 * Instantiates the given `module`, which can either be bytes or
 * a precompiled `WebAssembly.Module`.
 *
 * @param {{ module: SyncInitInput }} module - Passing `SyncInitInput` directly is deprecated.
 *
 * @returns {InitOutput}
 */
export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * If `module_or_path` is {RequestInfo} or {URL}, makes a request and
 * for everything else, calls `WebAssembly.instantiate` directly.
 *
 * @param {{ module_or_path: InitInput | Promise<InitInput> }} module_or_path - Passing `InitInput` directly is deprecated.
 *
 * @returns {Promise<InitOutput>}
 */
export default function __wbg_init (module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;
