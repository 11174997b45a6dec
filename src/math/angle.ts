/** Degrees to radians: the site keeps angles in radians and writes them in degrees where people read them. */
export function degToRad(degrees: number): number {
  return (degrees * Math.PI) / 180;
}
