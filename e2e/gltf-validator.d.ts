/** The Khronos glTF validator's one call the tests use (the package ships no types). */
declare module 'gltf-validator' {
  export interface ValidationMessage { code: string; message: string; severity: number; pointer?: string }
  export interface ValidationReport { issues: { numErrors: number; numWarnings: number; numInfos: number; messages: ValidationMessage[] } }
  export function validateBytes(data: Uint8Array, options?: { uri?: string; externalResourceFunction?: (uri: string) => Promise<Uint8Array> }): Promise<ValidationReport>;
}
