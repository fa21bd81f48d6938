/* tslint:disable */
/* eslint-disable */
export const memory: WebAssembly.Memory;
export const analyze: (a: any, b: number) => [number, number, number];
export const branchesCsv: (a: any) => [number, number, number, number];
export const configSchema: () => [number, number, number];
export const defaultConfig: () => [number, number, number];
export const drawMesh: (a: any, b: any) => [number, number];
export const drawPlots: (a: any, b: any, c: any) => [number, number];
export const lastPlotsFigure: () => [number, number, number];
export const meshPanels: (a: any) => [number, number, number];
export const meshWarning: (a: any) => [number, number, number];
export const refinedConfigs: (a: any) => [number, number, number];
export const speedError: (a: number, b: number, c: number) => [number, number, number];
export const typicalSection: (a: any, b: any) => [number, number, number];
export const validateConfig: (a: any) => [number, number, number];
export const __wbindgen_malloc: (a: number, b: number) => number;
export const __wbindgen_realloc: (a: number, b: number, c: number, d: number) => number;
export const __wbindgen_free: (a: number, b: number, c: number) => void;
export const __wbindgen_exn_store: (a: number) => void;
export const __externref_table_alloc: () => number;
export const __wbindgen_externrefs: WebAssembly.Table;
export const __externref_table_dealloc: (a: number) => void;
export const __wbindgen_start: () => void;
