/**
 * vessel-hydro core: ship entities and hydrostatics, waves, closed-form / time-domain / frequency-domain
 * motions, catenary moorings and hawsers. Runs the same in Node and in a browser; never imports three or the DOM.
 *
 * The public surface is this explicit list (no `export *`): a name not listed here is internal and may change.
 * The API reference (TypeDoc, docs/api) documents exactly these names; tests/docs/api.test.ts checks that, and
 * docs/API.md names the stable contract among them. Layers as in docs/ARCHITECTURE.md, lowest first.
 */

// --- errors and warnings ---
export { VesselHydroError, type ErrorLocation } from './errors.js';
export { ignoreWarnings, type HydroWarning, type WarningHandler } from './warnings.js';

// --- math: complex numbers, matrices, rotations ---
export {
  cabs,
  cadd,
  carg,
  cdiv,
  cmul,
  complex,
  conj,
  cscale,
  csub,
  expi,
  fromPolar,
  type Complex,
} from './math/complex.js';
export { addBlock, addMatrix, zeroMatrix, type Matrix, type ReadonlyMatrix } from './math/matrix.js';
export { SingularMatrixError } from './math/lu.js';
export { rotationMatrixZyx } from './math/rotation.js';
export { OdeError } from './math/ode.js';

// --- environment: water, waves, spectra, irregular seas ---
export { defaultEnvironment, Environment, type EnvironmentOptions } from './environment/environment.js';
export {
  dispersionOmega,
  encounterFrequency,
  RegularWave,
  waveCelerity,
  waveGroupVelocity,
  wavelength,
  waveNumber,
  WaveParameterError,
  type RegularWaveOptions,
} from './environment/waves.js';
export {
  bretschneider,
  bretschneiderSpectrum,
  cos2sSpreading,
  discretiseSpreading,
  jonswap,
  jonswapSpectrum,
  PM_TP_OVER_T1,
  PM_TP_OVER_TZ,
  spectralMoments,
  SpectrumError,
  tabulatedSpectrum,
  type BretschneiderParams,
  type DirectionalSpreading,
  type JonswapParams,
  type JonswapSpectrum,
  type MomentOptions,
  type SpectralMoments,
  type SpectrumOptions,
  type SpectrumTable,
  type SpreadingDiscretisation,
  type SpreadingForm,
  type TabulatedSpectrumOptions,
  type WaveSpectrum,
} from './environment/spectra.js';
export { RandomSeedError, SeededRandom } from './environment/random.js';
export {
  IrregularSea,
  irregularSea,
  OceanGridEvaluator,
  type FrequencyBinning,
  type IrregularSeaOptions,
  type OceanGrid,
  type SeaComponents,
} from './environment/irregular.js';
export { waveRamp } from './environment/ramp.js';

// --- ship entities and hydrostatics ---
export {
  SpecError,
  type BaseObjectSpec,
  type BulkheadSpec,
  type CalculationParametersSpec,
  type DeckSpec,
  type DerivedObjectSpec,
  type FullnessCGMappingSpec,
  type HalfBreadthsSpec,
  type HullAttributesSpec,
  type HullSpec,
  type JsonValue,
  type NumberOrBlank,
  type ObjectOverrideSpec,
  type ObjectOverridesSpec,
  type ParseShipSpecOptions,
  type ReferenceStateSpec,
  type ShipSpec,
  type ShipStateSpec,
  type StructureSpec,
  type WeightInformationSpec,
} from './ship/spec.js';
export { Ship, type FloatingCondition, type MassProperties, type ShipOptions } from './ship/Ship.js';
export {
  DEFAULT_PRISMATIC_LENGTH_RATIO,
  Hull,
  type SectionProperties,
  type WaterplaneBounds,
  type WaterplaneProperties,
} from './ship/Hull.js';
export {
  draftAtMass,
  hullHydrostatics,
  HydrostaticsError,
  submergedVolume,
  type Hydrostatics,
  type HydrostaticsErrorCode,
} from './ship/hydrostatics.js';
export { Structure, type Inertia, type WeightComponent } from './ship/Structure.js';
export { hullSteelWeight, type HullSteelInputs } from './ship/hullSteelWeight.js';
export { BaseObject } from './ship/BaseObject.js';
export { DerivedObject } from './ship/DerivedObject.js';
export { ShipState, type ObjectState, type OverrideTarget } from './ship/ShipState.js';
export { type ShipWeight, type XYZ } from './ship/weight.js';
export { bodyToSpec, midshipBodyOrigin, specToBody, type BodyFrameOrigin } from './ship/frames.js';
export { scaleShip, type ScaleFactors, type ScaleShipOptions } from './ship/scale.js';

// --- hydrodynamic data: databases, RAO tables, DOF names, the coupled frequency-domain solve ---
export { DOF_NAMES, DOF_UNITS, dofIndex, dofLabel, dofName, type DofKey, type DofName } from './hydro/dofs.js';
export { TransferGrid, type AxisLookupOptions, type TransferData, type TransferGridOptions } from './hydro/grid.js';
export { HydroDatabase, type HydroBody, type HydroBodyInput, type HydroDatabaseData, type MeanDriftData, type WamitForceMatrices } from './hydro/database.js';
export { createPanelMesh, type PanelMesh } from './hydro/mesh/panelMesh.js';
export { RaoTable, raoTableFromWamit4, type RaoTableOptions } from './hydro/raoTable.js';
export { blockDiagonal, rigidBodyMassMatrix, type RigidBodyProperties } from './hydro/massMatrix.js';
// issue 14: BEM solver
export { solveBem, type BemBody, type BemOptions } from './hydro/bem/solver.js';
// issue 14: BEM solves split over workers (CLI worker threads, the hull-to-motions page's Web Workers)
export { databaseData, databaseTransferables, mergeByPeriod, splitInterleaved, type DatabaseData } from './hydro/databaseParts.js';
export { criticalDampingMatrix, naturalPeriod, solveRaos, type SolveRaosOptions } from './hydro/frequency.js';

// --- mooring lines, hawsers, fenders, stiffness ---
export { MooringError, type MooringErrorCode } from './mooring/errors.js';
export { CatenarySolution, solveCatenary } from './mooring/catenary/solution.js';
export { type CatenaryInitialGuess, type CatenaryInput, type CatenaryPoint, type CatenaryProfile, type CatenaryStiffness } from './mooring/catenary/input.js';
export { MooringLine, type MooringLineOptions, type MooringLineSpec } from './mooring/line.js';
export { mooringStiffness, MooringSystem, type MooringSystemOptions } from './mooring/system.js';
export { spreadMooring, type SpreadMooringOptions } from './mooring/layouts.js';
export {
  Fender,
  Hawser,
  hawserStiffness,
  type FenderOptions,
  type HawserOptions,
  type HawserStiffnessOptions,
  type SpringLinkMode,
  type SpringLinkOptions,
} from './mooring/hawser.js';

// --- readers and writers: ship specs, WAMIT, Nemoh, plain RAO tables ---
export { parseShipSpec } from './io/shipSpec.js';
export { WamitParseError, type ParseErrorDetail } from './io/text.js';
export {
  parseWamit1,
  parseWamit2,
  parseWamit3,
  parseWamit4,
  parseWamitFrc,
  parseWamitHst,
  parseWamitMmx,
  readWamit,
  type ReadWamitOptions,
  type Wamit1Data,
  type Wamit3Data,
  type Wamit4Data,
  type WamitFiles,
  type WamitFirstColumn,
  type WamitHstData,
  type WamitOptions,
} from './io/wamit.js';
export {
  parseNemohExcitation,
  parseNemohHydrostatics,
  parseNemohRadiation,
  readNemoh,
  type NemohFiles,
  type NemohOptions,
} from './io/nemoh.js';

// --- issue 14: meshes (panel meshes, their checks and hydrostatics, mesh files, WAMIT writer) ---
export {
  checkBodiesSeparate,
  flipNormals,
  meshBodiesOverlap,
  meshSize,
  MeshError,
  validatePanelMesh,
  type MeshErrorCode,
  type ValidateMeshOptions,
} from './hydro/mesh/validate.js';
export {
  meshHydrostatics,
  meshVolume,
  restoringMatrix,
  weightRestoring,
  type MeshHydrostatics,
  type MeshHydrostaticsOptions,
  type RestoringOptions,
} from './hydro/mesh/hydrostatics.js';
export { meshFromHull, type MeshFromHullOptions } from './hydro/mesh/fromHull.js';
export { waterplaneLid, type WaterplaneLidOptions } from './hydro/mesh/lid.js';
export { clipAtWaterline, meshSymmetry, moveMesh } from './hydro/mesh/transform.js';
export { meshFromCorners, type MeshFromCornersOptions } from './hydro/mesh/panelMesh.js';
export { parseGdf, parseNemohMesh, parseStl, writeGdf, type MeshReadOptions, type WriteGdfOptions } from './io/mesh.js';
export { writeWamit, type WriteWamitOptions, type WrittenWamitFiles } from './io/wamitWrite.js';
export {
  formatRaoTable,
  parseRaoTable,
  type PlainRaoTableData,
  type RaoTableParseOptions,
  type RaoTableUnits,
} from './io/raoTable.js';

// --- motion models (one contract) and response statistics ---
export { ClosedFormModel, hasPoseAt, type BodyPlacement, type LoadFunction, type MotionModel, type PoseAtTime } from './motion/model.js';
export { StillModel } from './motion/still.js';
export {
  JensenInputError,
  jensenParamsFromFloatingCondition,
  prepareJensenHull,
  type JensenFloatingConditionLike,
  type JensenHull,
  type JensenHullParams,
  type JensenOptions,
} from './motion/jensen/hull.js';
export { jensenMotions, type JensenMotions, type JensenWave } from './motion/jensen/motions.js';
export { JensenVessel, type JensenVesselOptions, type JensenVesselPlacement } from './motion/jensen/vessel.js';
export { JensenFleet, type FleetVessel, type JensenFleetOptions } from './motion/fleet.js';
export { RegularWaveResponse, type RaoWave, type RegularWaveResponseOptions } from './motion/regularWaveResponse.js';
export {
  FossenModel,
  FossenModelError,
  type CoriolisTerms,
  type FossenModelOptions,
  type FossenState,
} from './motion/fossen.js';
export {
  bemCoefficients,
  combineForces,
  earthFrameForces,
  regularWaveForces,
  regularWaveForcesFromDatabase,
  type BemCoefficientOptions,
  type BemCoefficients,
  type RegularWaveForceOptions,
} from './motion/fossenForces.js';
export {
  bargeCoefficients,
  BargeError,
  shipCoefficients,
  type BargeCoefficients,
  type BargeHydrostatics,
  type BargeParticulars,
  type ShipCoefficientOptions,
  type ShipCoefficients,
} from './motion/bargeCoefficients.js';
export { transferFromJensen, transferFromRaoTable, type RaoTableLike, type TransferFunction } from './motion/irregular/transferFunction.js';
export {
  dofChannel,
  dofChannels,
  pointMotionChannel,
  relativeMotionChannel,
  ResponseError,
  type BodyPoint,
  type CustomChannel,
  type LinearChannel,
  type PointMotionOptions,
  type RelativeMotionOptions,
  type ResponseChannel,
} from './motion/irregular/channels.js';
export {
  logFrequencies,
  momentsOfTable,
  mostProbableMaximum,
  responseSpectra,
  responseStatistics,
  seaResponseStatistics,
  statisticsFromMoments,
  transferMoments,
  transferSquared,
  type ResponseSpectrum,
  type ResponseStatistics,
  type SeaResponseOptions,
  type SeaState,
  type SpectralResponseOptions,
  type TransferMoments,
  type TransferSquaredOptions,
} from './motion/irregular/spectralStatistics.js';
export { IrregularResponse, type IrregularResponseOptions } from './motion/irregular/irregularResponse.js';
export {
  operabilityFraction,
  operabilityIndex,
  operabilityTable,
  type CallbackCriterion,
  type LimitedStatistic,
  type OperabilityCell,
  type OperabilityCriterion,
  type OperabilityOptions,
  type OperabilityTable,
  type StatisticLimit,
} from './motion/operability.js';

// --- motion: Cummins time domain ---
export { CumminsModel } from './motion/cummins/model.js';
export type { CumminsModelOptions } from './motion/cummins/options.js';
export { RadiationKernels, radiationKernels, type RadiationKernelOptions } from './motion/radiation/kernels.js';
export { fitRadiationStateSpace } from './motion/radiation/fit.js';
export type { RadiationFitOptions } from './motion/radiation/fitOptions.js';
export { RadiationStateSpace, type RadiationFitDiagnostics } from './motion/radiation/stateSpace.js';
export type { RadiationFitEntry } from './motion/radiation/entry.js';
export type { RadiationFitSection } from './motion/radiation/section.js';

// --- simulation: the one clock, scenarios, recorded processes ---
export { SimulationClock, type SimulationClockOptions } from './simulation/clock.js';
export {
  Scenario,
  type ScenarioBody,
  type ScenarioOptions,
  type ScenarioRecordOptions,
} from './simulation/scenario.js';
export type { Channel, ChannelRecord } from './channel.js';
export type { Sink, SinkOptions } from './simulation/sink.js';
export { ProcessRecorder, type ProcessRecorderOptions } from './simulation/process.js';
export { StreamingStatistics, type ChannelSummary, type StreamingStatisticsOptions } from './simulation/streamingStatistics.js';
// --- issue 15, operations page and operability study: one cell of a time-domain study ---
export { runTimeDomain, type RunTimeDomainOptions, type TimeDomainRunResult } from './simulation/runTimeDomain.js';

// --- issue 15: couplings, drift, statistics ---
export {
  fenderLoadDeflection,
  PNEUMATIC_FENDER_CURVE,
  ROPE_CURVES,
  ropeLoadElongation,
  type LoadDeflectionTable,
  type LoadElongationTable,
  type NormalisedFenderCurve,
  type NormalisedRopeCurve,
} from './mooring/linkTables.js';
export { CouplingLoads, couplingLoads, type BodyMooring, type CouplingLoadsOptions } from './mooring/couplings.js';
export { HullGap, waterlineOutline } from './mooring/gap.js';
export { parseWamitDrift, type WamitDriftData } from './io/wamit.js';
export {
  DriftError,
  DriftLoads,
  meanDriftCoefficients,
  meanDriftLoad,
  newmanForceSpectrum,
  slowDriftStd,
  type DriftLoadsOptions,
  type DriftSpectrumOptions,
  type SlowDriftStdOptions,
} from './hydro/drift.js';
export {
  recorderStatistics,
  statisticsToCSV,
  type ChannelStatistics,
  type ChannelStatisticsOptions,
  type NamedChannelStatistics,
  type RecorderStatisticsOptions,
} from './simulation/statistics.js';

// --- twin: measurements (records, CSV reader, live WebSocket stream) ---
export {
  CHANNEL_FORMS,
  ChannelProblem,
  classifyChannel,
  unitFactor,
  unitsOf,
  type ChannelKind,
  type HeaderCell,
  type MeasurementChannel,
  type UnitQuantity,
} from './twin/channels.js';
export {
  DEFAULT_GAP_TOLERANCE,
  findSegments,
  MeasurementRecord,
  type MeasuredBody,
  type MeasuredSeries,
  type MeasurementRecordData,
  type RecordSegment,
  type SeaStateInput,
  type SeaStateInputOptions,
  type SnapshotOptions,
} from './twin/record.js';
export { readMeasurementCsv, type CsvCell, type MeasurementCsvOptions } from './twin/csv.js';
export {
  MeasurementStream,
  type MeasurementStreamOptions,
  type ReconnectOptions,
  type StreamCounts,
  type StreamState,
  type WebSocketConstructor,
  type WebSocketLike,
} from './twin/stream.js';

// --- twin: sea-state estimation ---
export { detrend, spectralWindow, type CrossSpectra, type DetrendKind, type WelchOptions, type WindowKind } from './math/welch.js';
export { TwinError } from './twin/errors.js';
export { welchCrossSpectra } from './twin/spectral.js';
export {
  estimateSeaState,
  type DirectionalEstimate,
  type MotionRecord,
  type SeaStateDiagnostics,
  type SeaStateEstimate,
  type SeaStateEstimateOptions,
  type SeaStateUncertainty,
} from './twin/estimate.js';
export { raoTableFromJensen, type JensenTableOptions } from './twin/transfer.js';
export { synthesizeMeasurements, type MeasurementSynthesisOptions, type SynthesizedMeasurements } from './twin/synthesize.js';
export {
  compareChannels,
  evaluateAlarms,
  spectralStatistics,
  type AlarmLimit,
  type AlarmState,
  type ChannelComparison,
  type CompareOptions,
} from './twin/compare.js';
